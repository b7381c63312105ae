// Pass 3 of the DXF reader: model space, expanded through INSERTs, into pieces in mm,
// flattened to the chord tolerance, with one warning per kind of entity it skips.
// Layer rule: an entity on layer "0" inside a block takes the layer of the INSERT that places
// it (recursively); the layer filter applies to that effective layer of each drawn entity, not
// to the INSERTs themselves. Frozen or off layers are skipped unless --layer names them.
// It does NOT chain pieces into loops (finish_outline does) or read the file (scanner.hpp,
// collector.hpp). Private to the DXF reader.
//
// The class is one walk over the drawing; its parts live in one file per job:
//   builder.cpp   the walk, the layer rules, entity dispatch (where the point budget's refusal
//                 is named) and emit();
//   curves.cpp    ARC, CIRCLE and ELLIPSE;      polylines.cpp  LWPOLYLINE, POLYLINE and bulges;
//   splines.cpp   SPLINE (NURBS and fit points); blocks.cpp    INSERT expansion;
//   warnings.cpp  the skipped-entity warnings and the summaries for "nothing to cut".
//
// Use: Builder b(file, options, scan, entities.data, drawing); auto pieces = b.run(units);
// then, when pieces is empty, nothing_kept(), degenerate_summary() and skipped_summary() say why.
// run() appends its warnings to drawing.warnings.
#pragma once

#include <cstddef>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "formats/drawing.hpp"
#include "formats/dxf/affine.hpp"
#include "formats/dxf/entities.hpp"
#include "formats/dxf/records.hpp"
#include "geometry/chain.hpp"
#include "geometry/point_budget.hpp"

namespace kerf::formats::dxf {

namespace g = kerf::geometry;
using geometry::Polyline;

constexpr double kPi = std::numbers::pi;

// Entities listed by handle in one warning, and blocks named in one nesting path, before
// "and N more" / "...": a message stays one readable line
// (tests/bad/dxf/block_nesting_10000_deep.dxf).
constexpr size_t kMaxListed = 10;

struct Context {
  Affine m;           // entity coordinates to mm
  std::string layer;  // the INSERT's effective layer, for entities on layer "0"
  std::string via;    // ", in block X (INSERT handle H)..."
  int depth = 0;
};

class Builder {
 public:
  Builder(const std::string& file, const ReadOptions& options, const Scan& scan,
          const std::vector<Data>& data, Drawing& drawing);

  // The pieces of model space; `units` maps drawing units to mm.
  std::vector<geometry::Piece> run(const Affine& units);

  bool nothing_kept() const { return kept_layers_.empty(); }
  // "LINE line 9, SPLINE handle 2F": the entities skipped as zero length.
  std::string degenerate_summary() const;
  // "2 TEXT, 1 HATCH": the entities skipped as not cuttable.
  std::string skipped_summary() const;

 private:
  // Each record once, however many times its block is inserted; sets keep file order.
  using Bag = std::map<std::string, std::set<size_t>>;

  const Record& rec(size_t id) const { return scan_.records[id]; }
  std::string where(size_t id, const std::string& layer, const Context& ctx) const;
  [[noreturn]] void fail(size_t id, const std::string& layer, const Context& ctx,
                         const std::string& reason) const;
  void note(Bag& bag, const std::string& key, size_t id) { bag[key].insert(id); }

  // builder.cpp
  void walk(const std::vector<size_t>& ids, const Context& ctx, bool model_space);
  void entity(size_t id, const std::string& layer, const Context& ctx);
  std::optional<Affine> frame(size_t id, const Context& ctx, const Ext& e);
  double local_tol(const Affine& m) const { return opt_.tol.chord / m.stretch(); }
  void check_size(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                  double length, const char* what) const;
  void emit(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
            Polyline pts, bool closed);

  // curves.cpp
  void arc(size_t id, const std::string& layer, const Context& ctx, const ArcE& a);
  void ellipse(size_t id, const std::string& layer, const Context& ctx, const EllipseE& e);

  // polylines.cpp
  void polyline(size_t id, const std::string& layer, const Context& ctx, const PolyE& p);
  void append_vertex_records(size_t id, std::vector<Vtx>& v) const;
  void check_bulges(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                    const std::vector<Vtx>& v, bool closed) const;

  // splines.cpp
  void spline(size_t id, const std::string& layer, const Context& ctx, const SplineE& s);
  Polyline fit_spline(size_t id, const std::string& layer, const Context& ctx, const SplineE& s,
                      double tol);

  // blocks.cpp
  void insert(size_t id, const std::string& layer, const Context& ctx);

  // warnings.cpp
  std::string list(const std::set<size_t>& ids) const;
  void summarize(const Bag& bag, const std::string& verb, const std::string& why);
  // "N entities on A (n), B (m)": a bag of entities by layer.
  static std::string per_layer(const Bag& bag, const std::string& on = "on");
  void report();

  const std::string& file_;
  const ReadOptions& opt_;
  const Scan& scan_;
  const std::vector<Data>& data_;
  Drawing& drawing_;
  std::set<std::string> keep_;
  std::set<std::string> kept_layers_;
  std::vector<geometry::Piece> pieces_;
  std::vector<std::string> stack_;
  g::PointBudget points_;  // every entity flattens against it, INSERT copies included
  size_t inserts_ = 0;
  Bag unsupported_, paper_, tilted_, degenerate_, flattened3d_, fitted_, filtered_, hidden_;
};

}  // namespace kerf::formats::dxf
