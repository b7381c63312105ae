#include "planner/plan.hpp"

namespace kerf::planner {

char to_char(SectionType t) {
  switch (t) {
    case SectionType::O: return 'O';
    case SectionType::C: return 'C';
    case SectionType::I: return 'I';
    case SectionType::S: return 'S';
  }
  return '?';
}

char to_char(MoveKind k) {
  switch (k) {
    case MoveKind::O: return 'O';
    case MoveKind::C: return 'C';
    case MoveKind::I: return 'I';
    case MoveKind::S: return 'S';
    case MoveKind::Link: return 'L';
  }
  return '?';
}

MoveKind move_kind(SectionType t) {
  switch (t) {
    case SectionType::O: return MoveKind::O;
    case SectionType::C: return MoveKind::C;
    case SectionType::I: return MoveKind::I;
    case SectionType::S: return MoveKind::S;
  }
  return MoveKind::O;
}

const char* to_string(LinkKind k) {
  switch (k) {
    case LinkKind::Direct: return "direct";
    case LinkKind::Dubins: return "dubins";
    case LinkKind::DoubleDubins: return "double_dubins";
    case LinkKind::Search: return "search";
    case LinkKind::Travel: return "travel";
    case LinkKind::Pilot: return "pilot";
  }
  return "?";
}

TypeCounts count_by_type(const std::vector<Section>& sections) {
  TypeCounts counts;
  for (const Section& s : sections) counts.add(s.type);
  return counts;
}

double PathRun::length() const {
  double len = 0.0;
  for (size_t i = 1; i < points.size(); ++i) len += geometry::distance(points[i - 1].pose.p, points[i].pose.p);
  return len;
}

double Plan::cutting_length() const {
  double len = 0.0;
  for (const PathRun& r : path)
    if (r.direction > 0 && r.kind != MoveKind::Link) len += r.length();
  return len;
}

double Plan::reversing_length() const {
  double len = 0.0;
  for (const PathRun& r : path)
    if (r.direction < 0) len += r.length();
  return len;
}

double Plan::link_length() const {
  double len = 0.0;
  for (const PathRun& r : path)
    if (r.direction > 0 && r.kind == MoveKind::Link) len += r.length();
  return len;
}

double Plan::total_length() const { return cutting_length() + reversing_length() + link_length(); }

}  // namespace kerf::planner
