// The plan report's drawing, onto any Cairo context (docs/report.md). Everything is placed in
// page units (pt): a drawing is only mapped to the page by a scale and an offset, and every
// line width, mark and text size is fixed in pt, so a 10 mm part and a 10 m part are equally
// legible. This file lays out the pages (overview, details, parts, tables); the pieces are
// drawn by report_map (curve, sections, links, path), report_labels (marks and labels),
// report_insets (details), report_panel (title block and legend) and report_tables.
#include "exporters/report_draw.hpp"

#include <algorithm>
#include <optional>

#include "exporters/report_insets.hpp"
#include "exporters/report_map.hpp"
#include "exporters/report_panel.hpp"
#include "exporters/report_tables.hpp"

namespace kerf::exporters::detail {

void page_start(cairo_t* cr) {
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, kPageWidth, kPageHeight);
  colour(cr, kWhite);
  cairo_fill(cr);
  cairo_restore(cr);
}

void page_header(cairo_t* cr, const ReportInput& in, const std::string& what, int page) {
  font(cr, 15.0, true);
  const double w = text(cr, kMargin, kMargin + 12.0, "Cut plan: " + basename_of(in.summary.source_file), kBlack);
  font(cr, 10.0);
  text(cr, kMargin + w + 10.0, kMargin + 12.0, what, kGrey);
  font(cr, 7.0);
  std::string foot = "kerf " + (in.summary.kerf_version.empty() ? std::string("?") : in.summary.kerf_version) +
                     " · lengths in mm, x right, y up · page " + std::to_string(page);
  text(cr, kPageWidth - kMargin, kPageHeight - 14.0, foot, kGrey, Align::Right);
}

namespace {

void status_line(cairo_t* cr, const ReportInput& in) {
  font(cr, 9.5, true);
  const double y = kMargin + 28.0;
  if (in.summary.complete) {
    text(cr, kMargin, y, "Complete: every point of the target curve is cut.", kConvex);
  } else {
    bool remedy = false;
    for (const auto& u : in.unreachable) remedy = remedy || u.pilot_hole || !u.relief_cut.empty();
    text(cr, kMargin, y,
         "Incomplete: " + length_text(unreachable_length(in)) + " of the curve cannot be reached (orange). " +
             (remedy ? "See the pilot holes and relief cuts proposed." : "No pilot hole or relief cut was found."),
         kUnreachableText);
  }
}

// The side panel: the title block, then the legend, which always fits above the map's bottom
// (the title block gives up warning rows for it).
void side_panel(cairo_t* cr, const ReportInput& in, bool more_pages, ReportPlacement* placement) {
  constexpr double kGap = 6.0;  // between title block and legend
  const double x = kPageWidth - kMargin - kPanelWidth;
  const double legend_height = measured_legend_height(cr, x, kPanelWidth);
  Panel panel(cr, x, kMapTop, kPanelWidth);
  title_block(panel, in, more_pages, kMapBottom - kGap - legend_height);
  panel.gap(kGap);
  const double top = panel.y();
  legend(panel, cr);
  if (placement) {
    placement->legend = {x, top, kPanelWidth, panel.y() - top};
    placement->legend_room = {x, top, kPanelWidth, kMapBottom - top};
  }
}

// The PDF's side panel is the same on every page (the title block says there are more pages
// on all of them): drawn once into a recording surface that every page paints, which Cairo
// writes once, as a form (the sheet's 257 pages spent 0.2 s of CPU setting the panel afresh).
class PanelForm {
 public:
  PanelForm(cairo_t* page_cr, const ReportInput& in) {
    const cairo_rectangle_t page{0.0, 0.0, kPageWidth, kPageHeight};
    surface_ = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &page);
    cairo_t* cr = cairo_create(surface_);
    // Set as on the page itself: a recording surface's own font options hint the metrics,
    // which would move every glyph.
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_surface_get_font_options(cairo_get_target(page_cr), options);
    cairo_set_font_options(cr, options);
    cairo_font_options_destroy(options);
    side_panel(cr, in, true, nullptr);
    cairo_destroy(cr);
  }
  ~PanelForm() { cairo_surface_destroy(surface_); }
  PanelForm(const PanelForm&) = delete;
  PanelForm& operator=(const PanelForm&) = delete;
  void paint(cairo_t* cr) const {
    cairo_save(cr);
    cairo_set_source_surface(cr, surface_, 0.0, 0.0);
    cairo_paint(cr);
    cairo_restore(cr);
  }

 private:
  cairo_surface_t* surface_;
};

void draw_map_page(cairo_t* cr, const ReportInput& in, const MapBounds& bounds, const BBox& frame,
                   const std::string& what, int page, bool more_pages, const std::vector<Detail>& details, bool inset,
                   ReportPlacement* placement, const PanelForm* panel) {
  page_start(cr);
  page_header(cr, in, what, page);
  status_line(cr, in);
  const Rect area = map_area();
  const Xform t = fit(frame, area);
  std::optional<Rect> spot;
  if (inset && !details.empty()) {
    spot = inset_spot(in, t, area, details.front().frame);
  }
  cairo_save(cr);
  cairo_rectangle(cr, area.x, area.y, area.w, area.h);
  cairo_clip(cr);
  InkGrid grid(area);
  MapPainter painter(cr, in, t, grid, area, &bounds);
  painter.record_into(placement);
  if (placement) placement->map = {area.x, area.y, area.w, area.h};
  if (spot) {
    grid.mark_rect(*spot);
    painter.keep_out(*spot);
  }
  for (const Detail& d : details) {
    const Rect r = page_rect(d.frame, t);
    grid.mark_line({{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, {r.x, r.y}}, 2.0);
    const Rect letter{r.x, r.y - 11.0, 9.0, 10.0};
    grid.mark_rect(letter);
    painter.keep_out(letter);
  }
  painter.draw();
  // Every detail is marked where it is; the first also gets the inset when a corner is free.
  for (size_t i = 0; i < details.size(); ++i)
    if (!(spot && i == 0)) detail_marker(cr, details[i], t);
  if (spot) draw_inset(cr, in, details.front(), *spot, t, &bounds);
  cairo_restore(cr);
  frame_box(cr, area, kRule, 0.6);
  scale_bar(cr, t, area.x + 4.0, area.y + area.h + 14.0, 150.0, true);
  if (panel && more_pages && !placement) panel->paint(cr);
  else side_panel(cr, in, more_pages, placement);
}

BBox part_frame(const ReportInput& in, const ReportPart& part) {
  BBox b;
  auto add_loop = [&](int l) {
    if (l >= 0 && static_cast<size_t>(l) < in.loops.size()) add_points(b, in.loops[static_cast<size_t>(l)].points);
  };
  add_loop(part.outer);
  for (int h : part.holes) add_loop(h);
  // A little of the surroundings, so links and marks near the part show.
  const double pad = 0.08 * std::max(b.width(), b.height());
  if (!b.empty()) {
    b.add(Point{b.xmin - pad, b.ymin - pad});
    b.add(Point{b.xmax + pad, b.ymax + pad});
  }
  return b;
}

}  // namespace

ReportColour colour_of(char what) {
  Rgb c = kWhite;
  double alpha = 1.0;
  switch (what) {
    case 'O': case 'C': case 'I': case 'S': case 'L': c = type_colour(what); break;
    case 'R': c = kReverse; break;
    case 'U': c = kUnreachable, alpha = 0.55; break;
    case 'P': c = kPilot; break;
    case 'X': c = kRelief; break;
    case 'K': c = kClosure; break;
    default: break;
  }
  auto over_white = [alpha](double v) { return static_cast<int>(std::lround(255.0 * (1.0 - alpha * (1.0 - v)))); };
  return {over_white(c.r), over_white(c.g), over_white(c.b)};
}

ReportLayout layout_of_overview(const ReportInput& in) {
  const Xform t = fit(everything(in), map_area());
  return {kPageWidth, kPageHeight, t.scale, t.x0, t.y0};
}

void draw_document(cairo_t* cr, const ReportInput& in, bool all_pages, const DocumentHooks& hooks) {
  int page = 1;
  const BBox all = everything(in);
  const MapBounds bounds = map_bounds(in);  // once: every page's map skips what lies off it
  std::vector<Detail> details = find_details(in, fit(all, map_area()));
  // One page shows one detail, in its inset; the PDF gives each its own page as well.
  if (!all_pages && details.size() > 1) details.resize(1);
  if (hooks.bookmark) hooks.bookmark("Overview", page);
  const std::optional<PanelForm> panel = all_pages ? std::optional<PanelForm>(std::in_place, cr, in) : std::nullopt;
  const PanelForm* form = panel ? &*panel : nullptr;
  draw_map_page(cr, in, bounds, all, "overview", page, all_pages, details, true, hooks.placement, form);
  if (!all_pages) return;
  for (const Detail& d : details) {
    hooks.next_page();
    ++page;
    if (hooks.bookmark) hooks.bookmark("Detail " + d.name, page);
    draw_map_page(cr, in, bounds, d.frame, "detail " + d.name + ": " + d.why, page, true, {}, false, nullptr, form);
  }
  // A page per part up to kReportMaxPartPages; past that the parts table lists them (report_tables).
  if (in.parts.size() > 1 && in.parts.size() <= kReportMaxPartPages)
    for (size_t i = 0; i < in.parts.size(); ++i) {
      hooks.next_page();
      ++page;
      // The part's id as the parts table, plan.json and kerf info give it (from 0), then its place.
      const std::string what =
          "part " + std::to_string(i) + " (" + std::to_string(i + 1) + " of " + std::to_string(in.parts.size()) + ")";
      if (hooks.bookmark) hooks.bookmark("Part " + std::to_string(i), page);
      draw_map_page(cr, in, bounds, part_frame(in, in.parts[i]), what, page, true, {}, false, nullptr, form);
    }
  hooks.next_page();
  ++page;
  draw_tables(cr, in, hooks, page);
}

}  // namespace kerf::exporters::detail
