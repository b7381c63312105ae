// Marks and labels on one view (report_map.hpp): pilot holes, the start, order numbers,
// unreachable stretches and relief cuts, each where it hides least ink.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "exporters/report_map.hpp"

namespace kerf::exporters::detail {

void MapPainter::relief_labels() {
  auto mid = [this](const ReportUnreachable& u) -> std::optional<Point> {
    if (u.relief_cut.size() < 2) return std::nullopt;
    return 0.5 * (t_(u.relief_cut.front()) + t_(u.relief_cut.back()));
  };
  for (const auto& g : cluster(in_.unreachable, mid, 24.0)) {
    const ReportUnreachable& u = *g.front();
    const Point m = *mid(u);
    if (!visible(m)) continue;
    const Polyline page = to_page(u.relief_cut, t_, false);
    Point d = page.back() - page.front();
    d = d * (1.0 / std::max(1e-9, geometry::norm(d)));
    const Point n{-d.y, d.x};
    const std::string s = g.size() > 1 ? "relief cuts (" + std::to_string(g.size()) + ")" : "relief cut";
    font(cr_, 7.0, true);
    const double w = text_width(cr_, s) + 2.0;
    std::vector<Point> c;
    for (double along : {0.0, 0.25, -0.25, 0.4, -0.4})
      for (double side : {9.0, -9.0, 18.0, -18.0, 30.0, -30.0})
        c.push_back(m + d * (along * page_length(page)) + n * (side + (side > 0 ? 0.3 : -0.3) * w * std::abs(d.y)));
    if (const auto at = free_spot(c, w, 9.0)) place_label(*at, s, kRelief, 7.0);
  }
}

void MapPainter::pilot_mark(Point p, bool filled, size_t count) {
  if (!visible(p)) return;
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, p.x, p.y, 5.0, 0.0, 2 * M_PI);
  colour(cr_, filled ? kPilot : kWhite);
  cairo_fill_preserve(cr_);
  colour(cr_, kPilot);
  cairo_set_line_width(cr_, 1.4);
  cairo_stroke(cr_);
  cairo_move_to(cr_, p.x - 8.0, p.y);
  cairo_line_to(cr_, p.x + 8.0, p.y);
  cairo_move_to(cr_, p.x, p.y - 8.0);
  cairo_line_to(cr_, p.x, p.y + 8.0);
  colour(cr_, filled ? kWhite : kPilot);
  cairo_set_line_width(cr_, 1.0);
  cairo_stroke(cr_);
  grid_.mark_rect(around(p, 17.0, 17.0));
  const std::string s = count > 1 ? "pilot holes (" + std::to_string(count) + ")" : "pilot hole";
  font(cr_, 7.0, true);
  const double w = text_width(cr_, s) + 2.0;
  const auto at = free_spot({p + Point{11.0 + 0.5 * w, -6.0}, p + Point{-11.0 - 0.5 * w, -6.0}, p + Point{0.0, -14.0},
                             p + Point{0.0, 14.0}, p + Point{11.0 + 0.5 * w, 6.0}, p + Point{-11.0 - 0.5 * w, 6.0}},
                            w, 9.0);
  if (at) place_label(*at, s, kPilot, 7.0);
}

void MapPainter::pilot_leads() {
  for (size_t i = 0; i < in_.unreachable.size(); ++i) {
    const ReportUnreachable& u = in_.unreachable[i];
    if (!u.pilot_hole || u.points.empty()) continue;
    if (bounds_) {  // the lead runs from the hole to a point of the stretch: within both's box
      BBox b = bounds_->unreachable[i];
      b.add(*u.pilot_hole);
      if (!near_view(b)) continue;
    }
    const Point hole = t_(*u.pilot_hole);
    Point nearest = t_(u.points.front());
    for (const Point& q : u.points)
      if (geometry::distance(t_(q), hole) < geometry::distance(nearest, hole)) nearest = t_(q);
    dashes(cr_, 1.0, 2.5);
    line({hole, nearest}, kPilot, 0.9);
    no_dashes(cr_);
  }
}

void MapPainter::pilot_holes() {
  struct Hole {
    Point at;
    bool used;
  };
  std::vector<Hole> holes;
  for (const auto& p : in_.pilot_holes) holes.push_back({p.at, p.used});
  for (const auto& u : in_.unreachable)
    if (u.pilot_hole) holes.push_back({*u.pilot_hole, false});
  // One mark per place: proposed holes that the plan lists as used are drawn filled.
  const auto groups = cluster(holes, [this](const Hole& h) -> std::optional<Point> { return t_(h.at); }, 12.0);
  for (const auto& g : groups) {
    bool used = false;
    std::vector<Point> distinct;
    for (const Hole* h : g) {
      used = used || h->used;
      bool seen = false;
      for (const Point& q : distinct) seen = seen || geometry::distance(q, h->at) < 1e-6;
      if (!seen) distinct.push_back(h->at);
    }
    pilot_mark(t_(g.front()->at), used, distinct.size());
  }
}

void MapPainter::start_mark() {
  for (const auto& r : in_.runs) {
    if (r.points.size() < 2) continue;
    const Polyline page = to_page(r.points, t_, false);
    const Point p = page.front();
    if (!visible(p)) return;
    Point u = page.size() > 1 ? page[1] - page[0] : Point{1.0, 0.0};
    u = u * (1.0 / std::max(1e-9, geometry::norm(u)));
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, p.x, p.y, 6.5, 0.0, 2 * M_PI);
    colour(cr_, kWhite);
    cairo_fill_preserve(cr_);
    colour(cr_, kBlack);
    cairo_set_line_width(cr_, 1.6);
    cairo_stroke(cr_);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, p.x, p.y, 2.6, 0.0, 2 * M_PI);
    cairo_fill(cr_);
    // A heading arrow, so the first move's direction is read at a glance.
    const Point a = p + u * 9.0, b = p + u * 22.0;
    line({a, b}, kBlack, 1.6, 1.0, CAIRO_LINE_CAP_BUTT);
    arrowhead(cr_, b, u, 7.0, kBlack);
    grid_.mark_rect(around(p, 15.0, 15.0));
    font(cr_, 8.0, true);
    const double w = text_width(cr_, "START") + 2.0;
    const Point n{u.y, -u.x};
    std::vector<Point> c;
    for (double side : {1.0, -1.0})
      for (double along : {-0.4, 0.6, -1.0})
        c.push_back(p + n * (side * 13.0) + u * (along * w));
    c.push_back(p - u * (9.0 + 0.5 * w));
    if (const auto at = free_spot(c, w, 10.0)) place_label(*at, "START", kBlack, 8.0);
    return;
  }
}

void MapPainter::order_badges() {
  std::vector<const ReportSection*> cut;
  for (const auto& s : in_.sections)
    if (s.order >= 0 && loop_points(s.loop) && may_show(&MapBounds::loops, static_cast<size_t>(s.loop)))
      cut.push_back(&s);  // a badge off the view is not drawn: its loop's arc table is not built
  std::sort(cut.begin(), cut.end(), [](auto* a, auto* b) { return a->order < b->order; });
  constexpr double kR = 6.5;
  for (const ReportSection* s : cut) {
    const LoopArc& loop = arc(s->loop);
    const double mid = s->s0 + 0.5 * section_span(*s, loop.perimeter());
    const Point on = t_(loop.point_at(mid));
    if (!visible(on)) continue;
    const Point u = page_tangent(loop, mid, t_);
    // Waste lies right of the loop's direction (outer CCW, holes CW); right is (-u.y, u.x)
    // with y down. Badges go there first, then to the other side.
    const Point n{-u.y, u.x};
    std::vector<Point> c;
    for (double d : {11.0, 20.0, -11.0, 32.0, -20.0, 46.0})
      for (double along : {0.0, 12.0, -12.0, 24.0, -24.0}) c.push_back(on + n * d + u * along);
    const auto spot = free_spot(c, 2 * kR + 2.0, 2 * kR + 2.0);
    if (!spot) continue;
    const Point at = *spot;
    if (geometry::distance(at, on) > 14.0) stroke_line(cr_, {on, at}, type_colour(s->type), 0.6);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, at.x, at.y, kR, 0.0, 2 * M_PI);
    colour(cr_, kWhite);
    cairo_fill_preserve(cr_);
    colour(cr_, type_colour(s->type));
    cairo_set_line_width(cr_, 1.4);
    cairo_stroke(cr_);
    const std::string n_text = std::to_string(s->order + 1);
    font(cr_, n_text.size() > 2 ? 5.5 : 7.0, true);
    text(cr_, at.x, at.y + 2.5, n_text, kBlack, Align::Centre);
    grid_.mark_rect(around(at, 2 * kR + 2.0, 2 * kR + 2.0));
    take(around(at, 2 * kR + 2.0, 2 * kR + 2.0));
  }
}

void MapPainter::unreachable_labels() {
  // Stretches of one loop close together on the page share one label.
  struct Group {
    int loop;
    BBox box;
    double length = 0.0;
    int count = 0;
    std::vector<size_t> members;  // indices into in_.unreachable
  };
  std::vector<Group> groups;
  // Each loop's groups, in the order they began: a stretch only joins a group of its loop,
  // so the first of these that is near is the first of all groups (the sheet's 600 stretches
  // tried every group on each of its 400 pages).
  std::map<int, std::vector<size_t>> of_loop;
  for (size_t i = 0; i < in_.unreachable.size(); ++i) {
    const auto& u = in_.unreachable[i];
    // A group's label is drawn only when its box's centre is on the view, and the box lies
    // within its loop's stretches' box: a loop whose box misses the view has no label here.
    if (bounds_ && misses_view(bounds_->unreachable_loop[i])) continue;
    // The page box of the stretch's points: the map is a scale and a shift (y flipped), so
    // the box's corners map to the mapped points' box, the same doubles.
    BBox mm;
    if (bounds_) mm = bounds_->unreachable[i];
    else add_points(mm, u.points);
    if (mm.empty()) continue;
    BBox b;
    b.add(t_(Point{mm.xmin, mm.ymin}));
    b.add(t_(Point{mm.xmax, mm.ymax}));
    bool merged = false;
    std::vector<size_t>& mine = of_loop[u.loop];
    for (size_t k : mine) {
      Group& g = groups[k];
      if (b.xmin - 30.0 <= g.box.xmax && b.xmax + 30.0 >= g.box.xmin && b.ymin - 30.0 <= g.box.ymax &&
          b.ymax + 30.0 >= g.box.ymin) {
        g.box.add(b);
        g.length += u.length;
        ++g.count;
        g.members.push_back(i);
        merged = true;
        break;
      }
    }
    if (!merged) {
      mine.push_back(groups.size());
      groups.push_back({u.loop, b, u.length, 1, {i}});
    }
  }
  for (const auto& g : groups) {
    if (!visible({0.5 * (g.box.xmin + g.box.xmax), 0.5 * (g.box.ymin + g.box.ymax)})) continue;
    const std::string s = "unreachable " + length_text(g.length) + (g.count > 1 ? " (" + std::to_string(g.count) + ")" : "");
    font(cr_, 7.5, true);
    const double w = text_width(cr_, s) + 2.0;
    BBox halo = g.box;
    halo.add(Point{g.box.xmin - 5.0, g.box.ymin - 5.0});
    halo.add(Point{g.box.xmax + 5.0, g.box.ymax + 5.0});
    std::vector<Point> c = around_box(halo, w, 10.0);
    for (double d : {60.0, 80.0}) {
      c.push_back({0.5 * (halo.xmin + halo.xmax), halo.ymax + d});
      c.push_back({0.5 * (halo.xmin + halo.xmax), halo.ymin - d});
    }
    const auto spot = free_spot(c, w, 10.0);
    if (!spot) continue;
    const Point at = *spot;
    // A label pushed away from its stretch gets a leader, so it is not read as another's.
    const Rect box = around(at, w, 10.0);
    // The stretch's point nearest the label (the first of equals), mapped only for a label drawn.
    Point target = t_(in_.unreachable[g.members.front()].points.front());
    for (size_t m : g.members)
      for (const Point& q : in_.unreachable[m].points) {
        const Point p = t_(q);
        if (geometry::distance(p, at) < geometry::distance(target, at)) target = p;
      }
    const Point edge{std::clamp(target.x, box.x, box.x + box.w), std::clamp(target.y, box.y, box.y + box.h)};
    if (geometry::distance(edge, target) > 8.0) stroke_line(cr_, {edge, target}, kUnreachableText, 0.7);
    place_label(at, s, kUnreachableText, 7.5);
  }
}

}  // namespace kerf::exporters::detail
