// The Plan: what the section planner decides, as plain values. Timing and exporters read it;
// nothing in it refers back to planner internals.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/outline.hpp"
#include "geometry/types.hpp"
#include "planner/config.hpp"
#include "planner/dubins.hpp"

namespace kerf::planner {

enum class SectionType { O, C, I, S };
char to_char(SectionType t);

// What the blade is doing on a stretch of its path (the trajectory's `kind` column).
enum class MoveKind { O, C, I, S, Link };
char to_char(MoveKind k);
// What the blade does on a section of this type when it cuts it.
MoveKind move_kind(SectionType t);

struct PathPoint {
  geometry::Pose pose;  // heading = cutting direction, also while reversing
  double kappa = 0.0;   // signed curvature of the path here (1/mm, left positive)
};

// A maximal stretch of path with one kind, section, direction and cut.
struct PathRun {
  MoveKind kind = MoveKind::O;
  int section = -1;     // -1 for links
  int direction = 1;    // +1 forward (cutting), -1 reversing along earlier kerf
  int cut = 0;          // continuous blade-in-material run; a new one starts at a pilot hole
  std::vector<PathPoint> points;  // consecutive points joined by the path
  // Exact geometry (lines and arcs) when the run is made of them: links, branches, C loops.
  std::vector<DubinsSegment> exact;
  double length() const;
};

struct Section {
  int id = 0;
  int loop = 0;
  SectionType type = SectionType::O;
  double s0 = 0.0, s1 = 0.0;  // arc length interval on the loop (s1 < s0: wraps)
  double length = 0.0;
  int order = -1;             // position in cutting order, -1 if never cut
  int direction = 0;          // +1 along the loop's orientation, -1 against, 0 not followed
};

// A histogram over the four section types.
struct TypeCounts {
  std::array<int, 4> n{};
  void add(SectionType t) { ++n[static_cast<size_t>(t)]; }
  int of(SectionType t) const { return n[static_cast<size_t>(t)]; }
  int total() const { return n[0] + n[1] + n[2] + n[3]; }
};
TypeCounts count_by_type(const std::vector<Section>& sections);

// How a link was made (paper Algorithm 2, extended). The strings of to_string() are what
// the plan file, the report and G-code comments say: a file format, kept stable.
enum class LinkKind {
  Direct,        // end and start coincide in pose: no motion
  Dubins,        // one Dubins path in waste
  DoubleDubins,  // two, through the mirror point of a 2*Rmin reorientation disc
  Search,        // two, through a via pose in open waste
  Travel,        // between parts, from the end of one outer boundary
  Pilot,         // from a pilot hole inside a hole to the hole's start pose
};
const char* to_string(LinkKind k);

struct Link {
  int id = 0;
  LinkKind kind = LinkKind::Dubins;
  int from_section = -1, to_section = -1;
  double length = 0.0;
};

struct Unreachable {
  int loop = 0;
  double s0 = 0.0, s1 = 0.0, length = 0.0;
  std::vector<geometry::Point> points;  // the uncut stretch, sampled at <= 1 mm
  std::optional<geometry::Point> pilot_hole;
  std::vector<geometry::Point> relief_cut;  // a straight cut from waste, if one was found
  std::string reason;
};

struct PilotHole {
  int loop = 0;
  geometry::Point at;     // centre of the drilled hole
  bool used = false;
  geometry::Point blade;  // where the blade goes in: the centre, or the rim where it touches the curve
};

enum class PlanStatus { Complete, Incomplete };

struct Plan {
  PlanStatus status = PlanStatus::Complete;
  PlannerConfig config;
  geometry::Outline target;               // the curve the blade follows (after kerf offset)
  std::vector<geometry::Polyline> closure;  // boundary of the closure, for reports
  std::vector<Section> sections;
  std::vector<Link> links;
  std::vector<Unreachable> unreachable;
  std::vector<PilotHole> pilot_holes;
  std::vector<PathRun> path;
  std::vector<std::string> warnings;

  double cutting_length() const;    // forward, excluding links
  double reversing_length() const;
  double link_length() const;
  double total_length() const;
};

}  // namespace kerf::planner
