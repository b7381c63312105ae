#include "formats/dxf/builder.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "formats/dxf/values.hpp"
#include "formats/input_error.hpp"

namespace kerf::formats::dxf {

Builder::Builder(const std::string& file, const ReadOptions& options, const Scan& scan,
                 const std::vector<Data>& data, Drawing& drawing)
    : file_(file), opt_(options), scan_(scan), data_(data), drawing_(drawing), points_(options.max_points) {
  for (const std::string& l : options.layers) keep_.insert(upper(l));
}

std::vector<geometry::Piece> Builder::run(const Affine& units) {
  pieces_.reserve(scan_.model.size());  // a piece per entity of model space, more through INSERTs
  walk(scan_.model, Context{units, "", "", 0}, true);
  report();
  return std::move(pieces_);
}

std::string Builder::where(size_t id, const std::string& layer, const Context& ctx) const {
  std::string s = describe(rec(id));  // one per piece: appended in place, not through temporaries
  s.append(" on layer ").append(layer).append(ctx.via);
  return s;
}

void Builder::fail(size_t id, const std::string& layer, const Context& ctx,
                   const std::string& reason) const {
  throw InputError(file_, where(id, layer, ctx), reason);
}

void Builder::walk(const std::vector<size_t>& ids, const Context& ctx, bool model_space) {
  for (size_t id : ids) {
    const Record& r = rec(id);
    if (model_space && r.paper_space) {
      note(paper_, "paper space", id);
      continue;
    }
    const std::string& layer = (r.layer == "0" && !ctx.layer.empty()) ? ctx.layer : r.layer;
    if (r.type == "INSERT") {
      insert(id, layer, ctx);
      continue;
    }
    if (!keep_.empty() && !keep_.count(upper(layer))) {
      note(filtered_, layer, id);
      continue;
    }
    // What the drawing does not show is not cut, unless --layer names it.
    if (keep_.empty() && scan_.hidden_layers.count(upper(layer))) {
      note(hidden_, layer, id);
      continue;
    }
    kept_layers_.insert(upper(layer));
    entity(id, layer, ctx);
  }
}

void Builder::entity(size_t id, const std::string& layer, const Context& ctx) {
  const Record& r = rec(id);
  const Data& d = data_[id];
  const std::string& t = r.type;
  const bool supported = t == "LINE" || t == "ARC" || t == "CIRCLE" || t == "ELLIPSE" ||
                         t == "LWPOLYLINE" || t == "POLYLINE" || t == "SPLINE";
  if (!supported) {
    note(unsupported_, t, id);
    return;
  }
  if (std::holds_alternative<std::monostate>(d))
    fail(id, layer, ctx, "dxflib could not read this entity");
  try {
    if (const auto* l = std::get_if<LineE>(&d)) {
      points_.take(1);  // like a polyline's vertex: the chain it joins shares its other end
      emit(id, layer, ctx, ctx.m, {l->a, l->b}, false);
    } else if (const auto* a = std::get_if<ArcE>(&d)) {
      arc(id, layer, ctx, *a);
    } else if (const auto* e = std::get_if<EllipseE>(&d)) {
      ellipse(id, layer, ctx, *e);
    } else if (const auto* p = std::get_if<PolyE>(&d)) {
      polyline(id, layer, ctx, *p);
    } else if (const auto* s = std::get_if<SplineE>(&d)) {
      spline(id, layer, ctx, *s);
    }
  } catch (const g::PointLimitError& e) {  // the entity being flattened when the budget ran out
    fail(id, layer, ctx, e.what());
  }
}

// Returns the entity frame with its OCS, or nullopt (and a warning) if the entity
// is not parallel to the XY plane.
std::optional<Affine> Builder::frame(size_t id, const Context& ctx, const Ext& e) {
  const auto o = ocs(e);
  if (!o) {
    note(tilted_, rec(id).type, id);
    return std::nullopt;
  }
  return ctx.m.after(*o);
}

void Builder::check_size(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                         double length, const char* what) const {
  const double mm = length * m.stretch();
  if (!(mm <= opt_.tol.max_coordinate))
    fail(id, layer, ctx, std::string(what) + " of " + num(mm) + " mm is absurdly large");
}

void Builder::emit(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                   Polyline pts, bool closed) {
  for (Point& p : pts) {
    p = m.apply(p);
    if (!g::is_finite(p)) fail(id, layer, ctx, "a coordinate is not a finite number");
    if (std::abs(p.x) > opt_.tol.max_coordinate || std::abs(p.y) > opt_.tol.max_coordinate)
      fail(id, layer, ctx, "coordinate (" + num(p.x) + ", " + num(p.y) + ") mm is absurdly large");
  }
  if (!closed) {
    const Point first = pts.front();
    if (std::all_of(pts.begin(), pts.end(),
                    [&](Point p) { return g::distance(p, first) <= opt_.tol.join; })) {
      note(degenerate_, rec(id).type, id);
      return;
    }
  }
  pieces_.push_back({std::move(pts), where(id, layer, ctx)});
}

}  // namespace kerf::formats::dxf
