// Matching logged poses to the planned path (docs/diff.md, "How matching works").
//
// Each logged pose is matched to the nearest point of the planned path, but only within a
// window of the plan around the run's current progress: from a little behind it to a bounded
// distance ahead, measured in plan travel (the blade's cumulative path length, which keeps
// growing through reversals, unlike arc length along the drawing). Progress only moves
// forward, so a path that crosses itself or two laps over one circle are matched to the
// right pass, and a robot that is late but on the path is matched where it is, not where the
// clock says it should be. Where passes lie on each other (a reverse move on the kerf it just
// cut, saw-tooth teeth, a stop) place cannot tell them apart, so a candidate also pays for
// how far its plan time is from the time the run's (low-passed) lag predicts.
//
// Use: build a PlanPath from the trajectory, then match_log(path, log). The matcher does not
// compute figures (figures.hpp does) and never looks at the log's own reference columns, so
// a run log and a truth log are matched the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "diff/log.hpp"
#include "formats/trajectory.hpp"

namespace kerf::diff {

// The robot has left the start (and lag starts counting) once it is this far along the plan,
// and has arrived this far before its end; above pose noise (about 1 mm on the paper's
// robot), so a robot waiting at the start, or idling at the end, is not counted late.
inline constexpr double kDepartMm = 1.0;

struct PathPoint {
  double x = 0.0, y = 0.0;  // mm
};

// The plan as segments between consecutive trajectory rows (linear interpolation between rows
// follows the path to within 0.05 mm, docs/formats.md), with each row's blade travel and the
// planned stops (rows at one place). Use: PlanPath plan(read_trajectory(file), file), then
// match_log(plan, log) or diff(plan, log) (figures.hpp); it is read-only after construction.
class PlanPath {
 public:
  // Throws formats::InputError when the trajectory has fewer than two rows.
  PlanPath(const formats::Trajectory& trajectory, const std::string& path);

  size_t segments() const { return rows_.size() - 1; }
  const formats::TrajectoryRow& row(size_t i) const { return rows_[i]; }
  const std::vector<formats::TrajectoryRow>& rows() const { return rows_; }
  double travel(size_t row) const { return travel_[row]; }  // mm from the start to row
  double length() const { return travel_.back(); }           // mm of blade travel in all
  double duration() const { return rows_.back().t - rows_.front().t; }  // s

  // A segment's motion: dir +1 forward, -1 reverse, 0 stopped; its kind and section.
  int dir(size_t seg) const { return seg_dir_[seg]; }
  char kind(size_t seg) const { return seg_kind_[seg]; }
  int section(size_t seg) const { return seg_section_[seg]; }

  // The point at u (0..1) along a segment, mm.
  PathPoint point(size_t seg, double u) const {
    return {rows_[seg].x + u * (rows_[seg + 1].x - rows_[seg].x), rows_[seg].y + u * (rows_[seg + 1].y - rows_[seg].y)};
  }

  // The rows at the same place as row i, consecutive with it (a planned stop or dwell).
  size_t still_from(size_t i) const { return still_from_[i]; }
  size_t still_to(size_t i) const { return still_to_[i]; }

 private:
  std::vector<formats::TrajectoryRow> rows_;
  std::vector<double> travel_;
  std::vector<int> seg_dir_, seg_section_;
  std::vector<char> seg_kind_;
  std::vector<size_t> still_from_, still_to_;
};

// One logged row matched to the plan. Kept small: a 14-hour log has 10^6 of them.
struct Match {
  uint32_t log_row = 0;    // index into Log::rows
  uint32_t segment = 0;    // plan segment (rows segment and segment + 1)
  double u = 0.0;          // where on the segment, 0..1: PlanPath::point(segment, u)
  double plan_t = 0.0;     // s on the plan's clock at the matched point
  double progress = 0.0;   // mm of plan travel to the matched point
  double cross_track = 0.0;  // mm, signed distance from the path, left of the planned heading positive
  double lag = 0.0;          // s, how late the robot is (positive = behind the plan)
  double heading = 0.0;      // rad, logged minus planned heading, wrapped to (-pi, pi]
  bool timed = false;        // between leaving the start and reaching the end: lag counts
};

// The window's size. Defaults are named and explained in match.cpp.
struct MatchOptions {
  double ahead_mm;          // always searched ahead of the progress
  double ahead_per_move;    // plus this many times the robot's own move since the last row
  double ahead_per_error;   // plus this many times the last |cross-track|
  double behind_mm;         // searched behind the progress
  double time_weight;       // mm of distance a candidate pays per s of plan time away from the expected
  MatchOptions();
};

// Matches every row with a pose (rows with a NaN pose are skipped). O(window) per row.
// Throws std::length_error for a log or plan of 2^32 rows or more.
std::vector<Match> match_log(const PlanPath& plan, const Log& log, const MatchOptions& options = {});

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace kerf::diff
