// Details of small, busy places, zoomed in insets (report_insets.hpp).
#include "exporters/report_insets.hpp"

#include <algorithm>
#include <optional>

#include "exporters/report_map.hpp"

namespace kerf::exporters::detail {

namespace {

// Marks where the drawing puts lines, before drawing it, so an inset can go where none are.
void mark_geometry(InkGrid& grid, const ReportInput& in, const Xform& t) {
  for (const auto& l : in.loops) grid.mark_line(to_page(l.points, t, true), 6.0);
  for (const auto& c : in.closure) grid.mark_line(to_page(c, t, true), 3.0);
  for (const auto& r : in.runs) grid.mark_line(to_page(r.points, t, false), 6.0);
  for (const auto& u : in.unreachable) {
    grid.mark_line(to_page(u.points, t, false), 12.0);
    grid.mark_line(to_page(u.relief_cut, t, false), 6.0);
    if (u.pilot_hole) grid.mark_rect(around(t(*u.pilot_hole), 60.0, 20.0));
  }
  for (const auto& p : in.pilot_holes) grid.mark_rect(around(t(p.at), 60.0, 20.0));
}

// The drawing part of an inset: below its title, above its scale bar.
Rect inset_inner(const Rect& box) { return {box.x, box.y + 14.0, box.w, box.h - 36.0}; }

}  // namespace

std::vector<Detail> find_details(const ReportInput& in, const Xform& t) {
  struct Item {
    BBox box;  // drawing mm
    double unreachable = 0.0;
    int unreachable_count = 0;
    int saw_tooth = 0;
  };
  std::vector<Item> items;
  for (const auto& u : in.unreachable) {
    Item it;
    add_points(it.box, u.points);
    it.unreachable = u.length;
    it.unreachable_count = 1;
    if (!it.box.empty()) items.push_back(it);
  }
  std::vector<std::optional<LoopArc>> arcs(in.loops.size());  // built for loops with S sections
  for (const auto& s : in.sections) {
    // Only saw-tooth sections that are cut: their branches are what needs a closer look.
    if (s.type != 'S' || s.order < 0 || s.loop < 0 || static_cast<size_t>(s.loop) >= in.loops.size()) continue;
    std::optional<LoopArc>& arc = arcs[static_cast<size_t>(s.loop)];
    if (!arc) arc.emplace(in.loops[static_cast<size_t>(s.loop)].points);
    Item it;
    // The section itself, not its branches: they reach far back along the neighbours.
    add_points(it.box, arc->stretch(s.s0, s.s1, s.length));
    it.saw_tooth = 1;
    if (!it.box.empty()) items.push_back(it);
  }
  // Merge items that sit within 20 pt of each other on the overview.
  const double gap = 20.0 / t.scale;
  auto near = [gap](const BBox& a, const BBox& b) {
    return a.xmin - gap <= b.xmax && b.xmin - gap <= a.xmax && a.ymin - gap <= b.ymax && b.ymin - gap <= a.ymax;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < items.size() && !merged; ++i)
      for (size_t j = i + 1; j < items.size() && !merged; ++j)
        if (near(items[i].box, items[j].box)) {
          items[i].box.add(items[j].box);
          items[i].unreachable += items[j].unreachable;
          items[i].unreachable_count += items[j].unreachable_count;
          items[i].saw_tooth += items[j].saw_tooth;
          items.erase(items.begin() + static_cast<long>(j));
          merged = true;
        }
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.unreachable != b.unreachable ? a.unreachable > b.unreachable : a.saw_tooth > b.saw_tooth;
  });
  std::vector<Detail> out;
  for (const Item& it : items) {
    const double extent = std::max(it.box.width(), it.box.height());
    // Only what is too small to read on the overview, with enough context around it.
    if (extent * t.scale > 30.0) continue;
    const double half = std::max({0.7 * extent, 0.4 * in.summary.rmin, 15.0 / t.scale});
    if (half * t.scale > 35.0) continue;  // an inset would zoom less than about 3x
    const Point c{0.5 * (it.box.xmin + it.box.xmax), 0.5 * (it.box.ymin + it.box.ymax)};
    Detail d;
    d.frame.add(Point{c.x - half, c.y - half});
    d.frame.add(Point{c.x + half, c.y + half});
    d.name = std::string(1, static_cast<char>('A' + out.size()));
    std::string why;
    if (it.unreachable_count > 0)
      why = std::to_string(it.unreachable_count) + " unreachable (" + length_text(it.unreachable) + ")";
    if (it.saw_tooth > 0)
      why += std::string(why.empty() ? "" : ", ") + std::to_string(it.saw_tooth) + " saw-tooth section" +
             (it.saw_tooth > 1 ? "s" : "");
    d.why = why + fmt(" near (%.0f, ", c.x) + fmt("%.0f)", c.y);
    out.push_back(d);
    if (out.size() == 6) break;
  }
  return out;
}

std::optional<Rect> inset_spot(const ReportInput& in, const Xform& t, const Rect& area, const BBox& frame) {
  const Rect shown = page_rect(frame, t);
  InkGrid grid(area);
  mark_geometry(grid, in, t);
  // Room between the inset and the place it shows, for the connector.
  grid.mark_rect({shown.x - 16.0, shown.y - 16.0, shown.w + 32.0, shown.h + 32.0});
  const Point near{shown.x + 0.5 * shown.w, shown.y + 0.5 * shown.h};
  grid.freeze();
  for (double f : {0.46, 0.40, 0.34, 0.28, 0.24}) {
    const double side = f * std::min(area.w, area.h);
    const double w = side * 1.15, h = side;
    // An inset that magnifies less than 2.5x shows little the overview does not.
    if (fit(frame, inset_inner({0.0, 0.0, w, h}), kInsetPad).scale < 2.5 * t.scale) break;
    constexpr double m = 5.0;
    const Rect corners[] = {{area.x + area.w - w - m, area.y + area.h - h - m, w, h},
                            {area.x + area.w - w - m, area.y + m, w, h},
                            {area.x + m, area.y + area.h - h - m, w, h},
                            {area.x + m, area.y + m, w, h}};
    constexpr int kEmptyEnough = 4;  // a few cells of ink
    for (const Rect& r : corners)
      if (grid.cost(r) < kEmptyEnough) return r;
    std::optional<Rect> best;
    double best_d = 1e300;
    for (double y = area.y + m; y + h <= area.y + area.h - m; y += 8.0)
      for (double x = area.x + m; x + w <= area.x + area.w - m; x += 8.0) {
        const Rect r{x, y, w, h};
        const double d = geometry::distance(Point{x + 0.5 * w, y + 0.5 * h}, near);
        if (d < best_d && grid.cost(r) < kEmptyEnough) {
          best_d = d;
          best = r;
        }
      }
    if (best) return best;
  }
  return std::nullopt;
}

void detail_marker(cairo_t* cr, const Detail& d, const Xform& t) {
  const Rect r = page_rect(d.frame, t);
  dashes(cr, 2.0, 1.5);
  frame_box(cr, r, kGrey, 0.8);
  no_dashes(cr);
  font(cr, 8.0, true);
  label(cr, r.x + 1.0, r.y - 3.0, d.name, kGrey);
}

void draw_inset(cairo_t* cr, const ReportInput& in, const Detail& d, const Rect& box, const Xform& overview,
                const MapBounds* bounds) {
  // A connector from the marked box on the overview to the inset's nearest corner.
  const Rect m = page_rect(d.frame, overview);
  auto corners = [](const Rect& r) {
    return std::vector<Point>{{r.x, r.y}, {r.x + r.w, r.y}, {r.x, r.y + r.h}, {r.x + r.w, r.y + r.h}};
  };
  Point from = m.x < box.x ? Point{m.x + m.w, m.y} : Point{m.x, m.y}, to{box.x, box.y};
  for (Point a : corners(m))
    for (Point b : corners(box))
      if (geometry::distance(a, b) < geometry::distance(from, to)) from = a, to = b;
  dashes(cr, 2.0, 1.5);
  stroke_line(cr, {from, to}, kGrey, 0.6);
  no_dashes(cr);
  detail_marker(cr, d, overview);

  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  colour(cr, kWhite);
  cairo_fill(cr);
  const Rect inner = inset_inner(box);
  const Xform t = fit(d.frame, inner, kInsetPad);
  cairo_save(cr);
  cairo_rectangle(cr, inner.x, inner.y, inner.w, inner.h);
  cairo_clip(cr);
  InkGrid grid(inner);
  MapPainter(cr, in, t, grid, inner, bounds).draw();
  cairo_restore(cr);
  frame_box(cr, box, kGrey, 0.9);
  font(cr, 8.0, true);
  text(cr, box.x + 4.0, box.y + 10.0, "Detail " + d.name + fmt(", %.1fx", t.scale / overview.scale), kGrey);
  scale_bar(cr, t, box.x + 8.0, box.y + box.h - 18.0, 70.0, false);
}

}  // namespace kerf::exporters::detail
