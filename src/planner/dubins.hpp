// Dubins paths: shortest forward-only paths of bounded curvature between two poses.
// Plain value types and free functions; units mm and radians, + angles counter-clockwise.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::planner {

using geometry::Point;
using geometry::Pose;

// The six candidate words: L = left arc, R = right arc, S = straight.
enum class DubinsWord { LSL, LSR, RSL, RSR, RLR, LRL };
inline constexpr std::array<DubinsWord, 6> kAllDubinsWords = {
    DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
    DubinsWord::RSR, DubinsWord::RLR, DubinsWord::LRL};

std::string_view to_string(DubinsWord word);

// Tolerances of the construction. Tangencies (circles 0, 2 or 4 rho apart) are accepted
// this close, relative to max(rho, |coordinates|): the path then misses the goal by at most
// that much. Arcs within kDubinsAngleSnap radians of a full turn are dropped.
inline constexpr double kDubinsContactRelative = 1e-10;
inline constexpr double kDubinsAngleSnap = 1e-10;

enum class SegmentKind { Left, Right, Straight };
std::string_view to_string(SegmentKind kind);
// The kind of segment i (0, 1, 2) of a word: LSR's are Left, Straight, Right.
SegmentKind segment_kind(DubinsWord word, std::size_t i);

// One segment with its exact geometry. end.theta = start.theta + sweep (unwrapped), so
// headings along a path are continuous. A segment may have length 0 (then start == end).
struct DubinsSegment {
  SegmentKind kind = SegmentKind::Straight;
  double length = 0.0;  // arc length, mm
  Pose start;
  Pose end;
  Point centre;         // arcs only
  double radius = 0.0;  // arcs: rho; straight: 0
  double sweep = 0.0;   // signed turning angle, radians, + = CCW; 0 for straight
};

// Signed curvature of a segment: +1/rho (left), -1/rho (right), 0 (straight).
double curvature(const DubinsSegment& segment);
// Pose at arc length u (clamped to [0, segment.length]) along a segment.
Pose pose_at(const DubinsSegment& segment, double u);
// The same pose, with the sine and cosine of segment.start.theta given: many poses along one
// segment cost a sincos each.
Pose pose_at(const DubinsSegment& segment, double u, double start_sin, double start_cos);

struct DubinsPath {
  Pose start;
  Pose end;  // reached pose; equals the goal position, heading equal modulo 2*pi
  double rho = 0.0;
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths{};  // segment arc lengths, mm
  double length = 0.0;              // sum of lengths, mm
  std::array<DubinsSegment, 3> segments{};
};

// Shortest path of any word. Requires rho > 0 and finite poses (throws
// std::invalid_argument otherwise). Near-degenerate cases are resolved within the
// tolerances above, so coincident poses give length 0 and a heading difference within
// kDubinsAngleSnap of a whole turn needs no loop.
DubinsPath shortest_dubins(Pose from, Pose to, double rho);
// Length only (no geometry); same value as shortest_dubins(...).length, cheaper.
double shortest_dubins_length(Pose from, Pose to, double rho);
// The shortest path of one word, or nullopt if that word cannot connect the poses.
// For RLR/LRL both circle placements are considered and the shorter is returned.
std::optional<DubinsPath> dubins_path(Pose from, Pose to, double rho, DubinsWord word);
// Every word that connects the poses, in kAllDubinsWords order: the same paths as calling
// dubins_path for each word, at about half the cost (one change of frame for all six).
std::vector<DubinsPath> all_dubins_paths(Pose from, Pose to, double rho);

// One word that joins two poses, solved but not built: enough to order and filter
// candidates; dubins_build makes its path only for the words a caller goes on to test.
struct DubinsSolution {
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> normalized{};  // segment lengths in units of rho (arcs: angles)
  double length = 0.0;                 // mm: the built path's length, the same double
  double turn = 0.0;                   // rad: the sum of the built segments' |sweep|
};
struct DubinsSolutions {
  std::array<DubinsSolution, 6> words{};
  std::size_t count = 0;
  const DubinsSolution* begin() const { return words.data(); }
  const DubinsSolution* end() const { return words.data() + count; }
};
// Every word that connects the poses, shortest first, equal lengths in kAllDubinsWords
// order: the words of all_dubins_paths sorted by length, without building them.
DubinsSolutions dubins_solutions_by_length(Pose from, Pose to, double rho);
// The path of one solution from `from`: the same path all_dubins_paths builds for that word.
DubinsPath dubins_build(Pose from, double rho, const DubinsSolution& solution);
struct TrigPose;
// The same path, from a pose whose heading's sine and cosine are known (several words from one
// pose cost one sincos).
DubinsPath dubins_build(const TrigPose& from, double rho, const DubinsSolution& solution);

// A pose with its heading's sine and cosine, for callers that pair the same poses many times.
struct TrigPose {
  Pose pose;
  double sn = 0.0, cs = 1.0;
  TrigPose() = default;
  explicit TrigPose(Pose p);
};
// Bit i set (i indexing kAllDubinsWords): word i, if it connects the poses at all, turns
// (sum of |sweep|) more than pi. Decided by a few multiplications and square roots from
// the headings' sines and cosines, with margins far above their rounding; a word it cannot
// decide clearly keeps its bit clear. 0 for far or huge inputs (see dubins.cpp).
unsigned dubins_turn_beyond_pi(const TrigPose& from, const TrigPose& to, double rho);
// The solutions of dubins_solutions_by_length(from, to, rho) whose turn is at most
// max_turn, in the same order, carrying the same doubles. With max_turn <= pi the words
// dubins_turn_beyond_pi excludes are never solved: pairs that only loops join cost no
// atan2 or sincos.
DubinsSolutions dubins_solutions_within_turn(const TrigPose& from, const TrigPose& to, double rho,
                                             double max_turn);

// Pose at arc length s along the path (s clamped to [0, length]); heading unwrapped from
// path.start.theta.
Pose pose_at(const DubinsPath& path, double s);

// Poses along the path: both ends, every segment junction, and in between at most
// max_step apart in arc length; on arcs also so that every chord deviates from the arc by
// at most chord_tolerance. A zero-length path gives the single start pose.
std::vector<Pose> sample(const DubinsPath& path, double max_step,
                         double chord_tolerance = std::numeric_limits<double>::infinity());
// The same poses, in the same order, handed to `visit` one at a time as they are made; stops
// at the first for which `visit` returns false (and returns false). For tests that reject
// most candidates near their start: the rest of the path is never sampled.
bool visit_samples(const DubinsPath& path, double max_step, double chord_tolerance,
                   const std::function<bool(const Pose&)>& visit);

// The same poses by index, each made only when asked for (bit for bit as sample() makes it),
// with its arc length from the start: a test that knows a stretch of path lies in a disc
// skips the poses in it without making them. Holds a reference to the path.
class PathSamples {
 public:
  PathSamples(const DubinsPath& path, double max_step, double chord_tolerance);
  std::size_t size() const { return count_; }
  Pose pose(std::size_t i) const;
  // Arc length from the start to pose i, as the sum of the segments' fractions (within
  // rounding of the exact one).
  double arc(std::size_t i) const;

 private:
  struct Piece {
    std::size_t seg = 0, first = 0, n = 0;  // poses first..first+n-1 are k = 1..n of n pieces
    double start_arc = 0.0;
    mutable bool trig_known = false;  // sn, cs: sin and cos of the segment's start heading
    mutable double sn = 0.0, cs = 1.0;
  };
  const Piece& piece_of(std::size_t i) const;
  const DubinsPath& path_;
  std::array<Piece, 3> pieces_{};
  std::size_t npieces_ = 0, count_ = 1;
};

}  // namespace kerf::planner
