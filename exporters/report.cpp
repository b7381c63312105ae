// The plan report's surfaces: SVG, PDF and PNG, rendered to memory by the one drawing code
// path in report_draw.cpp on exporters/cairo_canvas.hpp's surfaces, then written atomically.
#include "exporters/report.hpp"

#include <cairo-pdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "exporters/cairo_canvas.hpp"
#include "exporters/report_draw.hpp"
#include "formats/atomic_file.hpp"

namespace kerf::exporters {
namespace {

constexpr const char* kWho = "report";  // prefixes Cairo's errors

std::string render_pdf(const ReportInput& in) {
  const std::string title = "Cut plan: " + in.summary.source_file;
  return canvas::pdf_bytes(detail::kPageWidth, detail::kPageHeight, title, kWho, [&in](canvas::Canvas& c) {
    detail::DocumentHooks hooks;
    hooks.next_page = [&c] { cairo_show_page(c.cr()); };
    hooks.bookmark = [&c](const std::string& name, int page) {
      const std::string link = "page=" + std::to_string(page);
      cairo_pdf_surface_add_outline(c.surface(), CAIRO_PDF_OUTLINE_ROOT, name.c_str(), link.c_str(),
                                    static_cast<cairo_pdf_outline_flags_t>(0));
    };
    detail::draw_document(c.cr(), in, true, hooks);
  });
}

std::string render_svg(const ReportInput& in) {
  return canvas::svg_bytes(detail::kPageWidth, detail::kPageHeight, kWho,
                           [&in](canvas::Canvas& c) { detail::draw_document(c.cr(), in, false, {}); });
}

std::string render_png(const ReportInput& in) {
  const int w = static_cast<int>(std::ceil(detail::kPageWidth * kPngPixelsPerPoint));
  const int h = static_cast<int>(std::ceil(detail::kPageHeight * kPngPixelsPerPoint));
  return canvas::png_bytes(w, h, kPngPixelsPerPoint, kWho,
                           [&in](canvas::Canvas& c) { detail::draw_document(c.cr(), in, false, {}); });
}

}  // namespace

const char* extension(ReportFormat f) {
  switch (f) {
    case ReportFormat::Svg: return "svg";
    case ReportFormat::Pdf: return "pdf";
    case ReportFormat::Png: return "png";
  }
  return "";
}

std::vector<ReportFormat> parse_report_formats(const std::string& list) {
  std::vector<ReportFormat> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    std::string item = list.substr(start, comma - start);
    item.erase(std::remove_if(item.begin(), item.end(), [](unsigned char ch) { return std::isspace(ch); }), item.end());
    std::transform(item.begin(), item.end(), item.begin(), [](unsigned char ch) { return std::tolower(ch); });
    ReportFormat f;
    if (item == "svg") f = ReportFormat::Svg;
    else if (item == "pdf") f = ReportFormat::Pdf;
    else if (item == "png") f = ReportFormat::Png;
    else throw std::invalid_argument("unknown report format '" + item + "' (expected svg, pdf or png)");
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    start = comma + 1;
  }
  return out;
}

std::string render_report(const ReportInput& input, ReportFormat format) {
  switch (format) {
    case ReportFormat::Svg: return render_svg(input);
    case ReportFormat::Pdf: return render_pdf(input);
    case ReportFormat::Png: return render_png(input);
  }
  throw std::invalid_argument("report: unknown format");
}

void write_reports(const ReportInput& input, const std::string& stem, const std::vector<ReportFormat>& formats) {
  for (ReportFormat f : formats) formats::write_file_atomically(stem + "." + extension(f), render_report(input, f));
}

ReportLayout overview_layout(const ReportInput& input) { return detail::layout_of_overview(input); }

ReportPlacement overview_placement(const ReportInput& input) {
  ReportPlacement placement;
  detail::DocumentHooks hooks;
  hooks.placement = &placement;
  // The SVG's drawing, the bytes thrown away: the records are what the drawing did.
  canvas::svg_bytes(detail::kPageWidth, detail::kPageHeight, kWho,
                    [&](canvas::Canvas& c) { detail::draw_document(c.cr(), input, false, hooks); });
  return placement;
}

ReportColour report_colour(char what) { return detail::colour_of(what); }

}  // namespace kerf::exporters
