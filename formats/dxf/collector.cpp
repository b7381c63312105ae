#include "formats/dxf/collector.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <initializer_list>

#include "formats/input_error.hpp"

namespace kerf::formats::dxf {
namespace {

class Collector : public DL_CreationAdapter {
 public:
  explicit Collector(const std::vector<Record>& records)
      : records_(records), data_(records.size()) {}

  std::vector<Data>& data() { return data_; }
  std::optional<int> insunits() const { return insunits_; }
  const std::optional<std::string>& mismatch() const { return mismatch_; }
  size_t groups0() const { return started_; }

  void processCodeValuePair(unsigned int code, const std::string&) override {
    if (code == 0) ++started_;
  }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits_ = value;
  }
  void addBlock(const DL_BlockData& d) override {
    if (Data* s = slot({"BLOCK"})) *s = BlockE{{d.bpx, d.bpy}, d.flags};
  }
  void addLine(const DL_LineData& d) override {
    if (Data* s = slot({"LINE"})) *s = LineE{{d.x1, d.y1}, {d.x2, d.y2}};
  }
  void addArc(const DL_ArcData& d) override {
    if (Data* s = slot({"ARC"})) *s = ArcE{{d.cx, d.cy}, d.radius, d.angle1, d.angle2, false, ext()};
  }
  void addCircle(const DL_CircleData& d) override {
    if (Data* s = slot({"CIRCLE"})) *s = ArcE{{d.cx, d.cy}, d.radius, 0, 360, true, ext()};
  }
  void addEllipse(const DL_EllipseData& d) override {
    if (Data* s = slot({"ELLIPSE"}))
      *s = EllipseE{{d.cx, d.cy}, {d.mx, d.my}, d.ratio, d.angle1, d.angle2, ext()};
  }
  void addPolyline(const DL_PolylineData& d) override {
    if (Data* s = slot({"LWPOLYLINE", "POLYLINE"})) *s = PolyE{d.flags, ext(), {}};
  }
  void addVertex(const DL_VertexData& d) override {
    Data* s = slot({"LWPOLYLINE", "VERTEX"});
    if (!s) return;
    const Vtx v{{d.x, d.y}, d.bulge};
    if (auto* p = std::get_if<PolyE>(s)) p->v.push_back(v);
    else *s = VertexE{v};
  }
  void addSpline(const DL_SplineData& d) override {
    if (Data* s = slot({"SPLINE"}))
      *s = SplineE{static_cast<int>(d.degree), d.flags, {d.tangentStartX, d.tangentStartY},
                   {d.tangentEndX, d.tangentEndY}, {}, {}, {}, {}};
  }
  // dxflib may replay arrays left over from an earlier SPLINE when a count group is
  // missing: take no more than the groups pass 1 saw in this one.
  void addControlPoint(const DL_ControlPointData& d) override {
    if (SplineE* sp = spline(); sp && sp->control.size() < records_[last()].n10) {
      sp->control.push_back({d.x, d.y});
      sp->weights.push_back(d.w);
    }
  }
  void addFitPoint(const DL_FitPointData& d) override {
    if (SplineE* sp = spline(); sp && sp->fit.size() < records_[last()].n11)
      sp->fit.push_back({d.x, d.y});
  }
  void addKnot(const DL_KnotData& d) override {
    if (SplineE* sp = spline(); sp && sp->knots.size() < records_[last()].n40)
      sp->knots.push_back(d.k);
  }
  void addInsert(const DL_InsertData& d) override {
    if (Data* s = slot({"INSERT"}))
      *s = InsertE{d.name, {d.ipx, d.ipy}, d.sx, d.sy, d.angle, d.cols, d.rows, d.colSp, d.rowSp,
                   ext()};
  }

 private:
  // dxflib hands over an entity when the group 0 after it arrives.
  size_t last() const { return started_ - 2; }

  Data* slot(std::initializer_list<const char*> types) {
    if (started_ < 2 || last() >= records_.size()) {
      if (!mismatch_) mismatch_ = "dxflib reported an entity outside the records";
      return nullptr;
    }
    const Record& r = records_[last()];
    for (const char* t : types)
      if (r.type == t) return &data_[last()];
    if (!mismatch_) mismatch_ = "dxflib and the structure check disagree at " + describe(r);
    return nullptr;
  }
  SplineE* spline() {
    if (started_ < 2 || last() >= records_.size()) return nullptr;
    return std::get_if<SplineE>(&data_[last()]);
  }
  Ext ext() {
    const double* d = getExtrusion()->getDirection();
    return {d[0], d[1], d[2]};
  }

  const std::vector<Record>& records_;
  std::vector<Data> data_;
  size_t started_ = 0;
  std::optional<int> insunits_;
  std::optional<std::string> mismatch_;
};

}  // namespace

Entities collect_entities(const std::string& file, const Scan& scan) {
  Collector collector(scan.records);
  {
    DL_Dxf dxf;
    if (!dxf.in(file, &collector)) throw InputError(file, "", "dxflib cannot open the file");
  }
  if (collector.mismatch()) throw InputError(file, "", *collector.mismatch());
  if (collector.groups0() < scan.records.size())
    throw InputError(file, "", "dxflib read fewer entities than the structure check found");
  return {std::move(collector.data()), collector.insunits()};
}

}  // namespace kerf::formats::dxf
