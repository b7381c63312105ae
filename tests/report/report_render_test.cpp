// What a reviewer sees: PDF pages rasterised by poppler (pdftoppm) and the PNG decoded by Cairo
// carry each section's colour where the section is; pdftotext finds the legend, the title
// block and the tables; the SVG is well-formed XML (libxml2). Synthetic inputs and real plans.
#include <cairo.h>
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstring>

#include "report_support.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::test {
namespace {

using exporters::ReportFormat;
using exporters::ReportLayout;

constexpr int kDpi = 144;  // 2 px per pt, as the PNG

Raster decode_png(const std::string& bytes) {
  struct Reader {
    const std::string* s;
    size_t at = 0;
  } reader{&bytes};
  auto read = [](void* closure, unsigned char* data, unsigned int length) {
    auto* r = static_cast<Reader*>(closure);
    if (r->at + length > r->s->size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, r->s->data() + r->at, length);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read, &reader);
  Raster r;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    r.width = cairo_image_surface_get_width(s);
    r.height = cairo_image_surface_get_height(s);
    r.px_per_pt = exporters::kPngPixelsPerPoint;
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        uint32_t px;
        std::memcpy(&px, data + y * stride + 4 * x, 4);
        r.rgb.push_back(static_cast<unsigned char>((px >> 16) & 0xff));
        r.rgb.push_back(static_cast<unsigned char>((px >> 8) & 0xff));
        r.rgb.push_back(static_cast<unsigned char>(px & 0xff));
      }
  }
  cairo_surface_destroy(s);
  return r;
}

// Samples each section at five places along its middle; its colour must show at most of them.
// Sections shorter than 6 pt on the page are too small to sample and are skipped.
void expect_section_colours(const Raster& r, const ReportInput& in, const ReportLayout& layout) {
  int checked = 0;
  for (const auto& s : in.sections) {
    if (s.loop < 0 || static_cast<size_t>(s.loop) >= in.loops.size()) continue;
    const Polyline& loop = in.loops[static_cast<size_t>(s.loop)].points;
    const double span = span_of(s, loop);
    if (span * layout.scale < 6.0) continue;
    int found = 0;
    for (double f : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      const Point p = layout.to_page(exporters::point_at(loop, s.s0 + f * span));
      found += colour_near(r, p, exporters::report_colour(s.type), kReportSearchPt, kReportColourLevels);
    }
    EXPECT_GE(found, 3) << "section " << s.id << " (" << s.type << ") on loop " << s.loop << ": its colour shows at "
                        << found << " of 5 places";
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

void expect_legend_and_title_block(const std::string& text, const std::string& source) {
  for (const char* words : {"Outside (O)", "Convex (C)", "Interior (I)", "Saw-tooth (S)", "Dubins link", "Reverse move",
                            "Unreachable", "Pilot hole", "Relief cut", "Closure curve", "Start of the cut",
                            "Cutting order"})
    EXPECT_NE(text.find(words), std::string::npos) << "legend lacks '" << words << "'";
  for (const char* words : {"Source", "Units", "Rmin", "Feed", "Sections", "Cut", "Reversed", "Linked", "Total travel",
                            "Est. time", "Complete"})
    EXPECT_NE(text.find(words), std::string::npos) << "title block lacks '" << words << "'";
  EXPECT_NE(text.find(source), std::string::npos);
  EXPECT_NE(text.find("127 mm"), std::string::npos);
  EXPECT_NE(text.find("mm/s"), std::string::npos);
}

void expect_well_formed_svg(const std::string& svg) {
  xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "report.svg", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
  ASSERT_NE(doc, nullptr) << "the SVG is not well-formed XML";
  xmlNodePtr root = xmlDocGetRootElement(doc);
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  ASSERT_NE(root->ns, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.w3.org/2000/svg");
  xmlChar* width = xmlGetProp(root, reinterpret_cast<const xmlChar*>("width"));
  ASSERT_NE(width, nullptr);
  EXPECT_NE(std::string(reinterpret_cast<const char*>(width)).find("pt"), std::string::npos);
  xmlFree(width);
  xmlFreeDoc(doc);
}

class ReportRender : public ::testing::Test {
 protected:
  TempDir dir_{"render"};

  std::string pdf_of(const ReportInput& in, const std::string& name) {
    const std::string path = dir_.file(name + ".pdf");
    write_bytes(path, exporters::render_report(in, ReportFormat::Pdf));
    return path;
  }
};

TEST_F(ReportRender, SyntheticPdfShowsEveryColourWhereItBelongs) {
  const ReportInput in = synthetic_input();
  const ReportLayout layout = exporters::overview_layout(in);
  const std::string pdf = pdf_of(in, "synthetic");
  const auto page = rasterise_pdf(pdf, 1, kDpi, dir_);
  ASSERT_TRUE(page);
  expect_section_colours(*page, in, layout);
  auto near = [&](Point drawing, char what, double radius) {
    return colour_near(*page, layout.to_page(drawing), exporters::report_colour(what), radius, kReportColourLevels);
  };
  EXPECT_TRUE(near({-40, 50}, 'L', kReportSearchPt)) << "the link is yellow";
  EXPECT_TRUE(near({30, 100}, 'R', 4.0)) << "the reverse move along the top is red, beside the cut";
  EXPECT_TRUE(near({40, 45}, 'U', 5.0)) << "the unreachable hole is banded orange";
  EXPECT_TRUE(near({50, 50}, 'P', 5.0)) << "the pilot hole is marked";
  EXPECT_FALSE(near({20, 80}, 'O', 4.0)) << "inside the part, away from every line, the page is blank";
  // The section colours are exclusive to their sections: the Interior pink is not on the bottom.
  EXPECT_FALSE(near({30, 0}, 'I', 1.0));
}

TEST_F(ReportRender, PngShowsTheSameDrawingAsThePdf) {
  const ReportInput in = synthetic_input();
  const Raster png = decode_png(exporters::render_report(in, ReportFormat::Png));
  ASSERT_GT(png.width, 0);
  expect_section_colours(png, in, exporters::overview_layout(in));
  const auto pdf = rasterise_pdf(pdf_of(in, "same"), 1, kDpi, dir_);
  ASSERT_TRUE(pdf);
  ASSERT_EQ(pdf->width, png.width);
  // One drawing code path: over the drawing, 4 x 4 pixel blocks of the two rasters agree but
  // for anti-aliasing, glyph hinting and poppler's rounding of the page height (1190.56 px).
  const ReportLayout layout = exporters::overview_layout(in);
  const Point a = layout.to_page({-42, 122}), b = layout.to_page({102, -22});  // the map only
  auto block = [](const Raster& r, int bx, int by) {
    int s[3] = {0, 0, 0};
    for (int y = by; y < by + 4; ++y)
      for (int x = bx; x < bx + 4; ++x) {
        const auto c = r.at(x, y);
        s[0] += c.r, s[1] += c.g, s[2] += c.b;
      }
    return exporters::ReportColour{s[0] / 16, s[1] / 16, s[2] / 16};
  };
  size_t differ = 0, inked = 0;
  for (int y = static_cast<int>(a.y * 2); y + 4 < static_cast<int>(b.y * 2); y += 4)
    for (int x = static_cast<int>(a.x * 2); x + 4 < static_cast<int>(b.x * 2); x += 4) {
      const auto p = block(png, x, y), q = block(*pdf, x, y);
      if (close_to(p, {255, 255, 255}, 8) && close_to(q, {255, 255, 255}, 8)) continue;
      ++inked;
      differ += !close_to(p, q, 64);
    }
  EXPECT_GT(inked, 500u);
  EXPECT_LT(static_cast<double>(differ), 0.03 * static_cast<double>(inked)) << differ << " of " << inked;
}

TEST_F(ReportRender, TextOfLegendTitleBlockAndTables) {
  const std::string pdf = pdf_of(synthetic_input(), "text");
  EXPECT_EQ(pdf_pages(pdf), 2);  // the overview and the tables: one part, nothing too small to see
  const std::string first = pdf_text(pdf, 1, 1);
  expect_legend_and_title_block(first, "synthetic_square.svg");
  EXPECT_NE(first.find("a warning the reviewer must see"), std::string::npos);
  EXPECT_NE(first.find("NO:"), std::string::npos) << "the title block says the plan is incomplete";
  const std::string tables = pdf_text(pdf, 2, 2);
  for (const char* words : {"Sections in cutting order", "Outside (O)", "Saw-tooth (S)", "Length (mm)", "Time (s)",
                            "Unreachable stretches", "no 2*Rmin disc fits in this hole", "pilot hole at (50.0, 50.0)",
                            "Links", "dubins", "Warnings"})
    EXPECT_NE(tables.find(words), std::string::npos) << "tables lack '" << words << "'";
}

TEST_F(ReportRender, LinesAndTextKeepTheirSizeFrom10mmTo10m) {
  // The bottom side is an Outside section: its band is as thick on the page at either size.
  auto band_pixels = [&](double size) {
    const ReportInput in = synthetic_input(size);
    const ReportLayout layout = exporters::overview_layout(in);
    const std::string pdf = pdf_of(in, "size" + std::to_string(static_cast<int>(size)));
    EXPECT_NE(pdf_text(pdf, 1, 1).find("Outside (O)"), std::string::npos);
    const auto page = rasterise_pdf(pdf, 1, kDpi, dir_);
    if (!page) return -1;
    const Point p = layout.to_page({0.4 * size, 0.0});
    const int x = static_cast<int>(std::lround(p.x * kDpi / 72.0));
    const int y0 = static_cast<int>(std::lround(p.y * kDpi / 72.0));
    const auto o = exporters::report_colour('O');
    int n = 0;
    for (int y = y0; y < y0 + 20 && close_to(page->at(x, y), o, kReportColourLevels); ++y) ++n;
    for (int y = y0 - 1; y > y0 - 20 && close_to(page->at(x, y), o, kReportColourLevels); --y) ++n;
    return n;
  };
  const int small = band_pixels(10.0), large = band_pixels(10000.0);
  EXPECT_GT(small, 2);
  EXPECT_NEAR(small, large, kReportWidthPixels);
  EXPECT_LE(large, 8) << "the band is about 2.8 pt = 5.6 px at 144 dpi";
}

TEST_F(ReportRender, SvgIsWellFormedXml) {
  expect_well_formed_svg(exporters::render_report(synthetic_input(), ReportFormat::Svg));
  expect_well_formed_svg(exporters::render_report(plan_sample("cardioid.svg").input, ReportFormat::Svg));
}

// Real plans of the samples the issue names.
class ReportRealPlan : public ReportRender, public ::testing::WithParamInterface<const char*> {};

TEST_P(ReportRealPlan, PdfShowsSectionsLegendAndTitleBlock) {
  const std::string name = GetParam();
  const RealPlan real = plan_sample(name);
  ASSERT_FALSE(real.input.sections.empty());
  const std::string pdf = pdf_of(real.input, "real");
  const int pages = pdf_pages(pdf);
  EXPECT_GE(pages, 2);
  const auto page = rasterise_pdf(pdf, 1, kDpi, dir_);
  ASSERT_TRUE(page);
  expect_section_colours(*page, real.input, exporters::overview_layout(real.input));
  expect_legend_and_title_block(pdf_text(pdf, 1, 1), name);
  const std::string all = pdf_text(pdf);
  EXPECT_NE(all.find("Sections in cutting order"), std::string::npos);
  if (!real.input.unreachable.empty()) {
    EXPECT_NE(all.find("Unreachable stretches"), std::string::npos);
  }
  expect_well_formed_svg(exporters::render_report(real.input, ReportFormat::Svg));
}

INSTANTIATE_TEST_SUITE_P(Samples, ReportRealPlan,
                         ::testing::Values("cardioid.svg", "keyhole.svg", "plate_holes.dxf", "rounded_cut.dxf",
                                           "square.svg"),
                         [](const auto& test_info) {
                           std::string n = test_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST_F(ReportRender, SeveralPartsGetAPageEach) {
  const std::string svg = dir_.file("two_parts.svg");
  write_bytes(svg,
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1400mm\" height=\"600mm\" viewBox=\"0 0 1400 600\">"
              "<rect x=\"100\" y=\"100\" width=\"400\" height=\"300\"/>"
              "<rect x=\"800\" y=\"100\" width=\"400\" height=\"300\"/></svg>\n");
  const pipeline::Result run = pipeline::run(svg, {}, {});
  ASSERT_EQ(run.drawing.outline.parts.size(), 2u);
  const ReportInput in = exporters::report_input(run.plan, run.trajectory, run.source);
  const std::string pdf = pdf_of(in, "parts");
  const int pages = pdf_pages(pdf);
  EXPECT_GE(pages, 4);  // overview, part 1, part 2, tables
  const std::string all = pdf_text(pdf);
  // Named by the id the parts table gives (from 0), then counted.
  EXPECT_NE(all.find("part 0 (1 of 2)"), std::string::npos);
  EXPECT_NE(all.find("part 1 (2 of 2)"), std::string::npos);
  EXPECT_NE(all.find("2 parts"), std::string::npos);
}

// The synthetic square and n - 1 copies of it in a row, each a part of its own.
ReportInput synthetic_parts(size_t n) {
  ReportInput in = synthetic_input();
  const exporters::ReportLoop square = in.loops[0];
  for (size_t i = 1; i < n; ++i) {
    exporters::ReportLoop copy = square;
    for (Point& p : copy.points) p.x += 150.0 * static_cast<double>(i);
    copy.part = static_cast<int>(i);
    in.loops.push_back(copy);
    in.parts.push_back({static_cast<int>(in.loops.size()) - 1, {}});
  }
  return in;
}

size_t count_of(const std::string& text, const std::string& words) {
  size_t n = 0;
  for (size_t at = text.find(words); at != std::string::npos; at = text.find(words, at + 1)) ++n;
  return n;
}

TEST_F(ReportRender, ManyPartsGetATableNotAPageEach) {
  const size_t most = exporters::kReportMaxPartPages;
  const std::string at_limit = pdf_of(synthetic_parts(most), "at_limit");
  const std::string past_limit = pdf_of(synthetic_parts(most + 1), "past_limit");
  // At the limit, a page per part; past it, none, and the parts table lists every part.
  EXPECT_NE(pdf_text(at_limit).find("part " + std::to_string(most - 1) + " (" + std::to_string(most) + " of " +
                                    std::to_string(most) + ")"),
            std::string::npos);
  const std::string past = pdf_text(past_limit);
  EXPECT_EQ(past.find("(1 of"), std::string::npos);
  EXPECT_LT(pdf_pages(past_limit) + static_cast<int>(most) - 5, pdf_pages(at_limit));
  EXPECT_NE(past.find("Parts"), std::string::npos);
  EXPECT_EQ(count_of(past, "100.0 x 100.0"), most + 1) << "a row per part, with its size";
  EXPECT_NE(past.find("(" + std::to_string(150 * most) + ".0, 0.0)"), std::string::npos) << "the last part's corner";
}

TEST_F(ReportRender, LongSectionListsStopAtTheirLimit) {
  const size_t most = exporters::kReportMaxSectionRows;
  ReportInput in = synthetic_input();
  const exporters::ReportSection first = in.sections[0];
  while (in.sections.size() < most) in.sections.push_back(first);
  const std::string at_limit = pdf_text(pdf_of(in, "rows_at_limit"));
  EXPECT_EQ(at_limit.find("more sections"), std::string::npos);
  for (int i = 0; i < 7; ++i) in.sections.push_back(first);
  const std::string past = pdf_text(pdf_of(in, "rows_past_limit"));
  EXPECT_NE(past.find("... and 7 more sections not shown here"), std::string::npos);
  // Every synthetic section is followed along its loop: a row each, and none past the limit.
  EXPECT_EQ(count_of(at_limit, "along the loop"), most);
  EXPECT_EQ(count_of(past, "along the loop"), most);
}

TEST_F(ReportRender, SmallBusyPlacesGetADetail) {
  // The cardioid's cusp (branches and passes a few mm apart) is a few mm on the overview.
  const RealPlan real = plan_sample("cardioid.svg");
  const std::string pdf = pdf_of(real.input, "detail");
  const std::string all = pdf_text(pdf);
  EXPECT_NE(all.find("detail A"), std::string::npos);
  EXPECT_NE(pdf_text(pdf, 1, 1).find("Detail A"), std::string::npos) << "the overview carries the inset";
}

}  // namespace
}  // namespace kerf::test
