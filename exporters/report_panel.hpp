// Internal to kerf_exporter_report: the side panel of a map page, a column of headed rows
// (the title block, report_title.cpp) and of legend entries (report_legend.cpp). Use: a Panel
// at its top-left corner and width; heading(), row(), entry() and gap() each move it down;
// y() is where the next one goes.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <string>

#include "exporters/report_cairo.hpp"

namespace kerf::exporters::detail {

class Panel {
 public:
  Panel(cairo_t* cr, double x, double y, double w) : cr_(cr), x_(x), y_(y), w_(w) {}
  double y() const { return y_; }

  void heading(const std::string& s) {
    font(cr_, 9.0, true);
    text(cr_, x_, y_ + 9.0, s, kBlack);
    y_ += 13.0;
    cairo_move_to(cr_, x_, y_ - 1.0);
    cairo_line_to(cr_, x_ + w_, y_ - 1.0);
    colour(cr_, kRule);
    cairo_set_line_width(cr_, 0.6);
    cairo_stroke(cr_);
    y_ += 3.0;
  }

  // The height row(key, value) takes (its value wrapped to the panel).
  double row_height(const std::string& value, bool bold = false) const {
    font(cr_, 7.5, bold);
    return 10.5 + 9.0 * static_cast<double>(std::max<size_t>(1, wrap(cr_, value, w_ - kKey).size()) - 1);
  }

  void row(const std::string& key, const std::string& value, Rgb c = kBlack, bool bold = false) {
    font(cr_, 7.5);
    text(cr_, x_, y_ + 7.5, key, kGrey);
    font(cr_, 7.5, bold);
    const auto lines = wrap(cr_, value, w_ - kKey);
    for (size_t i = 0; i < lines.size(); ++i) {
      text(cr_, x_ + kKey, y_ + 7.5, lines[i], c);
      y_ += i + 1 < lines.size() ? 9.0 : 0.0;
    }
    y_ += 10.5;
  }

  void gap(double d) { y_ += d; }

  // A legend entry: a sample drawn by `sample` into a 30 x 10 pt box, then words.
  template <typename F>
  void entry(const std::string& words, F sample) {
    constexpr double kSample = 34.0;
    cairo_save(cr_);
    sample(x_, y_ + 1.0, 30.0, 10.0);
    cairo_restore(cr_);
    font(cr_, 7.5);
    const auto lines = wrap(cr_, words, w_ - kSample);
    for (size_t i = 0; i < lines.size(); ++i) {
      text(cr_, x_ + kSample, y_ + 8.5, lines[i], kBlack);
      if (i + 1 < lines.size()) y_ += 9.0;
    }
    y_ += 13.0;
  }

 private:
  static constexpr double kKey = 62.0;  // width of a row's key column
  cairo_t* cr_;
  double x_, y_, w_;
};

// "20 (O 6, C 6, I 4, S 4)"
std::string section_counts(const ReportInput& in);
double unreachable_length(const ReportInput& in);  // mm, all stretches

// The plan's figures: source, tool, lengths, time, completeness and the first warnings, as
// many of those as end above `bottom` (the rest are counted: the PDF's last page lists all).
void title_block(Panel& p, const ReportInput& in, bool more_pages, double bottom);

// A sample and a line of words for everything the map draws.
void legend(Panel& p, cairo_t* cr);

// The height legend() takes in a panel of width w at x, measured by drawing it into a group
// that is thrown away (the same context: the same fonts and wrapping).
double measured_legend_height(cairo_t* cr, double x, double w);

}  // namespace kerf::exporters::detail
