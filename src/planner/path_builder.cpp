#include "planner/path_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/invariant.hpp"

namespace kerf::planner {

void PathBuilder::end_cut() {
  while (steps_.size() > 1 && steps_.back().dir < 0 && steps_.back().cut == cut_) steps_.pop_back();
  stack_.clear();
}

void PathBuilder::begin_cut(const geometry::Pose& pose) {
  end_cut();
  // A cut that only placed the blade (its start led nowhere) is replaced, not left empty.
  if (!steps_.empty() && steps_.size() - 1 == cut_begin_) steps_.pop_back();
  else ++cut_;
  cut_begin_ = steps_.size();
  Step s;
  s.pt.pose = pose;
  s.kind = MoveKind::Link;
  s.cut = cut_;
  s.dir = 0;
  steps_.push_back(s);
  stack_.assign(1, steps_.size() - 1);
}

void PathBuilder::step(const geometry::Pose& pose, double kappa, MoveKind kind, int section, int dir,
                       int exact) {
  steps_.push_back({.pt = {pose, kappa}, .kind = kind, .section = section, .dir = dir, .cut = cut_, .exact = exact});
  if (dir > 0) stack_.push_back(steps_.size() - 1);
}

void PathBuilder::dubins(const DubinsPath& path, MoveKind kind, int section) {
  if (path.length <= 0) return;
  exact_.push_back({});
  for (const DubinsSegment& seg : path.segments)
    if (seg.length > 0) exact_.back().push_back(seg);
  const int id = static_cast<int>(exact_.size()) - 1;
  // Chords within 0.01 mm of the arcs, so readers that interpolate linearly stay on the path.
  const std::vector<geometry::Pose> poses = sample(path, 5.0, 0.01);
  const double c1 = path.lengths[0], c2 = c1 + path.lengths[1];
  double s_acc = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) {
    const double chord = geometry::distance(poses[i - 1].p, poses[i].p);
    const double mid = s_acc + 0.5 * chord;  // which segment this chord samples
    s_acc += chord;
    const size_t seg = mid < c1 ? 0 : (mid < c2 ? 1 : 2);
    step(poses[i], curvature(path.segments[seg]), kind, section, 1, id);
  }
}

void PathBuilder::reverse_along(const std::vector<size_t>& indices) {
  if (indices.size() < 2) return;
  if (stack_.size() < indices.size() ||
      !std::equal(indices.begin(), indices.end(), stack_.end() - static_cast<std::ptrdiff_t>(indices.size())))
    throw std::logic_error("reverse_along: not the end of the kerf stack");
  for (size_t j = 1; j < indices.size(); ++j)
    KERF_ASSERT(indices[j] > indices[j - 1] && steps_[indices[j]].dir > 0,
                "the kerf stack holds forward steps in the order they were cut");
  stack_.resize(stack_.size() - indices.size() + 1);
  for (size_t j = indices.size() - 1; j-- > 0;) {
    const Step& arrive = steps_[indices[j + 1]];  // the motion being undone
    Step s = steps_[indices[j]];
    s.kind = arrive.kind;
    s.section = arrive.section;
    s.dir = -1;
    s.cut = cut_;
    s.exact = -1;
    s.pt.kappa = arrive.pt.kappa;
    steps_.push_back(s);
  }
  KERF_ASSERT(geometry::distance(pose().p, steps_[indices.front()].pt.pose.p) == 0.0,
              "reversing ends where the retraced kerf began");
}

std::vector<PathRun> PathBuilder::runs() const {
  std::vector<PathRun> out;
  for (size_t i = 1; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    const bool new_cut = s.cut != steps_[i - 1].cut;
    PathRun* cur = out.empty() ? nullptr : &out.back();
    if (new_cut || !cur || cur->kind != s.kind || cur->section != s.section || cur->direction != s.dir ||
        cur->cut != s.cut) {
      if (new_cut) continue;  // the first step of a cut only places the blade
      PathRun r;
      r.kind = s.kind;
      r.section = s.section;
      r.direction = s.dir;
      r.cut = s.cut;
      r.points.push_back(steps_[i - 1].pt);
      out.push_back(std::move(r));
      cur = &out.back();
    }
    cur->points.push_back(s.pt);
    if (s.exact >= 0 && (i == 1 || steps_[i - 1].exact != s.exact || cur->points.size() == 2)) {
      if (cur->exact.empty() || steps_[i - 1].exact != s.exact)
        cur->exact.insert(cur->exact.end(), exact_[s.exact].begin(), exact_[s.exact].end());
    }
  }
  return out;
}

}  // namespace kerf::planner
