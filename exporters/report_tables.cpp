// The PDF's tables (report_tables.hpp).
#include "exporters/report_tables.hpp"

#include <algorithm>

#include "exporters/report_cairo.hpp"
#include "exporters/report_page.hpp"

namespace kerf::exporters::detail {

namespace {

struct Column {
  const char* title;
  double width;
  Align align;
};

class Table {
 public:
  Table(cairo_t* cr, const ReportInput& in, const DocumentHooks& hooks, int& page)
      : cr_(cr), in_(in), hooks_(hooks), page_(page) {}

  void begin(const std::string& title, std::vector<Column> cols) {
    cols_ = std::move(cols);
    title_ = title;
    if (y_ + 60.0 > kPageHeight - 40.0) new_page();
    if (hooks_.bookmark) hooks_.bookmark(title, page_);
    font(cr_, 11.0, true);
    text(cr_, kMargin, y_ + 11.0, title, kBlack);
    y_ += 20.0;
    header();
  }

  // One row; `swatch` colours a small bar before the first cell.
  void row(const std::vector<std::string>& cells, const Rgb* swatch = nullptr, Rgb c = kBlack) {
    constexpr double kRow = 12.0;
    font(cr_, 7.5);
    std::vector<std::vector<std::string>> lines;
    size_t height = 1;
    for (size_t i = 0; i < cols_.size() && i < cells.size(); ++i) {
      lines.push_back(wrap(cr_, cells[i], cols_[i].width - 6.0, &widths_));
      if (lines.back().empty()) lines.back().push_back("");
      height = std::max(height, lines.back().size());
    }
    const double h = kRow + 9.0 * static_cast<double>(height - 1);
    if (y_ + h > kPageHeight - 40.0) {
      new_page();
      header();
    }
    if (stripe_) {
      cairo_rectangle(cr_, kMargin, y_, total_width(), h);
      cairo_set_source_rgb(cr_, 0.96, 0.96, 0.96);
      cairo_fill(cr_);
    }
    stripe_ = !stripe_;
    double x = kMargin;
    font(cr_, 7.5);  // again: a new page's header set its own
    GlyphRun run(cr_);  // the row's cells, one Cairo call (and one PDF text object)
    for (size_t i = 0; i < lines.size(); ++i) {
      double cx = x + 3.0;
      if (i == 0 && swatch) {
        cairo_rectangle(cr_, cx, y_ + 3.0, 10.0, 6.0);
        colour(cr_, *swatch);
        cairo_fill(cr_);
        cx += 14.0;
      }
      for (size_t k = 0; k < lines[i].size(); ++k) {
        const double ty = y_ + 8.5 + 9.0 * static_cast<double>(k);
        if (cols_[i].align == Align::Right) run.add(x + cols_[i].width - 3.0, ty, lines[i][k], Align::Right);
        else run.add(cx, ty, lines[i][k]);
      }
      x += cols_[i].width;
    }
    run.show(c);
    y_ += h;
  }

  void gap(double d) { y_ += d; }

  // A line of grey text under the rows, in the table's own font.
  void note(const std::string& line) {
    constexpr double kNote = 14.0;
    if (y_ + kNote > kPageHeight - 40.0) new_page();
    font(cr_, 7.5);
    text(cr_, kMargin + 3.0, y_ + 10.0, line, kGrey);
    y_ += kNote;
  }

  void start() { first_page(); }

 private:
  double total_width() const {
    double w = 0.0;
    for (const auto& c : cols_) w += c.width;
    return w;
  }

  void first_page() {
    page_start(cr_);
    page_header(cr_, in_, "tables", page_);  // each table names itself, and "(continued)" on a new page
    y_ = kMapTop - 20.0;
  }

  void new_page() {
    hooks_.next_page();
    ++page_;
    first_page();
    if (!title_.empty()) {
      font(cr_, 11.0, true);
      text(cr_, kMargin, y_ + 11.0, title_ + " (continued)", kBlack);
      y_ += 20.0;
    }
  }

  void header() {
    font(cr_, 7.5, true);
    double x = kMargin;
    GlyphRun run(cr_);
    for (const auto& c : cols_) {
      if (c.align == Align::Right) run.add(x + c.width - 3.0, y_ + 8.0, c.title, Align::Right);
      else run.add(x + 3.0, y_ + 8.0, c.title);
      x += c.width;
    }
    run.show(kBlack);
    y_ += 11.0;
    cairo_move_to(cr_, kMargin, y_);
    cairo_line_to(cr_, kMargin + total_width(), y_);
    colour(cr_, kBlack);
    cairo_set_line_width(cr_, 0.6);
    cairo_stroke(cr_);
    y_ += 1.5;
    stripe_ = false;
  }

  cairo_t* cr_;
  const ReportInput& in_;
  const DocumentHooks& hooks_;
  int& page_;
  WordWidths widths_;  // at the rows' font, 7.5 pt regular
  std::vector<Column> cols_;
  std::string title_;
  double y_ = 0.0;
  bool stripe_ = false;
};

const char* direction_text(int direction) {
  return direction > 0 ? "along the loop" : direction < 0 ? "against the loop" : "not followed";
}

int part_of(const ReportInput& in, int loop) {
  return loop >= 0 && static_cast<size_t>(loop) < in.loops.size() ? in.loops[static_cast<size_t>(loop)].part : -1;
}

// In cutting order, the sections never cut last; the first kReportMaxSectionRows of them.
void sections_table(Table& t, const ReportInput& in) {
  std::vector<const ReportSection*> secs;
  for (const auto& s : in.sections) secs.push_back(&s);
  std::stable_sort(secs.begin(), secs.end(), [](auto* a, auto* b) {
    if ((a->order < 0) != (b->order < 0)) return a->order >= 0;
    return a->order < b->order;
  });
  t.begin("Sections in cutting order",
          {{"Type", 110, Align::Left}, {"Order", 45, Align::Right}, {"Section id", 60, Align::Right},
           {"Loop", 40, Align::Right}, {"Part", 40, Align::Right}, {"From s (mm)", 70, Align::Right},
           {"To s (mm)", 70, Align::Right}, {"Length (mm)", 70, Align::Right}, {"Time (s)", 60, Align::Right},
           {"Direction", 110, Align::Left}});
  for (size_t i = 0; i < secs.size() && i < kReportMaxSectionRows; ++i) {
    const ReportSection& s = *secs[i];
    const Rgb sw = type_colour(s.type);
    const int part = part_of(in, s.loop);
    t.row({std::string(type_name(s.type)) + " (" + s.type + ")", s.order >= 0 ? std::to_string(s.order + 1) : "not cut",
           std::to_string(s.id), std::to_string(s.loop), part >= 0 ? std::to_string(part) : "-", fmt("%.1f", s.s0),
           fmt("%.1f", s.s1), fmt("%.1f", s.length), fmt("%.1f", s.time), direction_text(s.direction)},
          &sw);
  }
  if (secs.size() > kReportMaxSectionRows)
    t.note("... and " + std::to_string(secs.size() - kReportMaxSectionRows) +
           " more sections not shown here: the plan's .plan.json lists every one");
}

// One row a part: where it is, its size, its sections and what of it is not reached.
void parts_table(Table& t, const ReportInput& in) {
  std::vector<size_t> sections(in.parts.size(), 0);
  std::vector<double> unreached(in.parts.size(), 0.0);
  auto index = [&](int loop) {
    const int part = part_of(in, loop);
    return part >= 0 && static_cast<size_t>(part) < in.parts.size() ? static_cast<size_t>(part) : in.parts.size();
  };
  for (const auto& s : in.sections)
    if (const size_t i = index(s.loop); i < in.parts.size()) ++sections[i];
  for (const auto& u : in.unreachable)
    if (const size_t i = index(u.loop); i < in.parts.size()) unreached[i] += u.length;
  t.begin("Parts", {{"Part", 40, Align::Right}, {"Outer loop", 60, Align::Right}, {"Holes", 45, Align::Right},
                    {"From (x, y) mm", 110, Align::Left}, {"Size (mm)", 110, Align::Left},
                    {"Sections", 55, Align::Right}, {"Unreachable (mm)", 90, Align::Right}});
  for (size_t i = 0; i < in.parts.size(); ++i) {
    const ReportPart& part = in.parts[i];
    BBox b;
    if (part.outer >= 0 && static_cast<size_t>(part.outer) < in.loops.size())
      add_points(b, in.loops[static_cast<size_t>(part.outer)].points);
    const std::string from = b.empty() ? "-" : fmt("(%.1f, ", b.xmin) + fmt("%.1f)", b.ymin);
    const std::string size = b.empty() ? "-" : fmt("%.1f x ", b.width()) + fmt("%.1f", b.height());
    t.row({std::to_string(i), std::to_string(part.outer), std::to_string(part.holes.size()), from, size,
           std::to_string(sections[i]), fmt("%.1f", unreached[i])});
  }
}

void unreachable_table(Table& t, const ReportInput& in) {
  t.begin("Unreachable stretches (orange on the drawing)",
          {{"#", 25, Align::Right}, {"Loop", 35, Align::Right}, {"From s", 50, Align::Right},
           {"To s", 50, Align::Right}, {"Length (mm)", 60, Align::Right}, {"Near (x, y) mm", 95, Align::Left},
           {"Remedy", 150, Align::Left}, {"Reason", 320, Align::Left}});
  for (size_t i = 0; i < in.unreachable.size(); ++i) {
    const auto& u = in.unreachable[i];
    std::string near = u.points.empty() ? "-" : fmt("(%.1f, ", u.points.front().x) + fmt("%.1f)", u.points.front().y);
    std::string remedy;
    if (u.pilot_hole) remedy = "pilot hole at " + fmt("(%.1f, ", u.pilot_hole->x) + fmt("%.1f)", u.pilot_hole->y);
    if (!u.relief_cut.empty()) remedy += std::string(remedy.empty() ? "" : "; ") + "relief cut";
    if (remedy.empty()) remedy = "none found";
    t.row({std::to_string(i + 1), std::to_string(u.loop), fmt("%.1f", u.s0), fmt("%.1f", u.s1), fmt("%.1f", u.length),
           near, remedy, u.reason},
          nullptr, kBlack);
  }
}

void links_table(Table& t, const ReportInput& in) {
  t.begin("Links (yellow on the drawing)", {{"Link", 40, Align::Right}, {"Kind", 100, Align::Left},
                                            {"From section", 80, Align::Right}, {"To section", 80, Align::Right},
                                            {"Length (mm)", 80, Align::Right}});
  for (const auto& l : in.links)
    t.row({std::to_string(l.id), l.kind, l.from_section >= 0 ? std::to_string(l.from_section) : "-",
           l.to_section >= 0 ? std::to_string(l.to_section) : "-", fmt("%.1f", l.length)});
}

void warnings_table(Table& t, const ReportInput& in) {
  t.begin("Warnings", {{"#", 25, Align::Right}, {"Warning", 760, Align::Left}});
  for (size_t i = 0; i < in.summary.warnings.size(); ++i) t.row({std::to_string(i + 1), in.summary.warnings[i]});
}

}  // namespace

void draw_tables(cairo_t* cr, const ReportInput& in, const DocumentHooks& hooks, int& page) {
  Table t(cr, in, hooks, page);
  t.start();
  // The parts first: on a sheet of many parts, the one summary of each (and the only one past
  // kReportMaxPartPages parts).
  if (in.parts.size() > 1) {
    parts_table(t, in);
    t.gap(14.0);
  }
  sections_table(t, in);
  if (!in.unreachable.empty()) {
    t.gap(14.0);
    unreachable_table(t, in);
  }
  if (!in.links.empty()) {
    t.gap(14.0);
    links_table(t, in);
  }
  if (!in.summary.warnings.empty()) {
    t.gap(14.0);
    warnings_table(t, in);
  }
}

}  // namespace kerf::exporters::detail
