// Table cells are wrapped by summing each word's width (exporters/report_cairo.hpp, wrap): the
// lines must break where measuring every candidate line whole, as Cairo sets it, breaks them.
#include <cairo.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "exporters/cairo_text.hpp"
#include "exporters/report_cairo.hpp"

namespace kerf::test {
namespace {

namespace d = exporters::detail;

// The definition: a word joins the line when the line with it, measured whole, still fits.
std::vector<std::string> by_measuring_each_candidate(cairo_t* cr, const std::string& s, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush = [&] {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && exporters::typeset::text_width(cr, candidate) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char ch : s) {
    if (ch == ' ') flush();
    else word += ch;
  }
  flush();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

class Page {
 public:
  Page() : surface_(cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr)), cr_(cairo_create(surface_)) {
    exporters::typeset::font(cr_, 7.5);
  }
  ~Page() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Page(const Page&) = delete;
  Page& operator=(const Page&) = delete;
  cairo_t* cr() const { return cr_; }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

std::string random_text(std::mt19937& rng) {
  static const std::string letters = "abcdefghijklmnopqrstuvwxyzIMW0123456789.,;:()*-/";
  std::uniform_int_distribution<int> words(1, 50), len(1, 12), pick(0, static_cast<int>(letters.size()) - 1),
      spaces(1, 8);
  std::string s;
  for (int w = words(rng); w > 0; --w) {
    for (int k = len(rng); k > 0; --k) s += letters[static_cast<size_t>(pick(rng))];
    s += spaces(rng) == 1 ? "  " : " ";  // now and then a double space, which makes no empty word
  }
  return s;
}

TEST(Wrap, BreaksWhereMeasuringEveryCandidateLineDoes) {
  const Page page;
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> width(10.0, 320.0);
  int multi_line = 0;
  d::WordWidths widths;  // shared by every cell, as a table shares it
  for (int i = 0; i < 2000; ++i) {
    const std::string s = random_text(rng);
    const double w = width(rng);
    const std::vector<std::string> got = d::wrap(page.cr(), s, w);
    const std::vector<std::string> want = by_measuring_each_candidate(page.cr(), s, w);
    EXPECT_EQ(got, want) << "width " << w << ": " << s;
    EXPECT_EQ(d::wrap(page.cr(), s, w, &widths), want) << "with known widths, width " << w << ": " << s;
    multi_line += got.size() > 1;
  }
  EXPECT_GT(multi_line, 1000);  // the breaks were exercised, not only one-line cells
}

// Widths set to a candidate line's own width: a line exactly as wide as the limit fits, where
// the sum of advances could round to either side of it (wrap measures such lines whole).
TEST(Wrap, LinesExactlyAsWideAsTheLimitBreakAsMeasured) {
  const Page page;
  std::mt19937 rng(7);
  for (int i = 0; i < 500; ++i) {
    const std::string s = random_text(rng);
    const std::vector<std::string> whole = by_measuring_each_candidate(page.cr(), s, 1e9);
    ASSERT_EQ(whole.size(), 1u);
    const std::string& line = whole.front();
    const size_t cut = line.find(' ', line.size() / 2);
    if (cut == std::string::npos) continue;
    const double w = exporters::typeset::text_width(page.cr(), line.substr(0, cut));
    EXPECT_EQ(d::wrap(page.cr(), s, w), by_measuring_each_candidate(page.cr(), s, w)) << s;
  }
}

}  // namespace
}  // namespace kerf::test
