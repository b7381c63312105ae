#include "planner/dubins.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "tests/support/tolerances.hpp"

using namespace kerf::planner;
using kerf::test::kDubinsEndpointRelative;
using kerf::test::kDubinsLengthRelative;

namespace {
constexpr double kPi = std::numbers::pi;

// Magnitude the endpoint error is measured against.
double scale_of(Pose a, Pose b, double rho) {
  return std::max({rho, std::abs(a.p.x), std::abs(a.p.y), std::abs(b.p.x), std::abs(b.p.y)});
}

double heading_error(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

// Independent of the library's chord form: rotate about the centre.
Pose integrate(Pose at, SegmentKind kind, double length, double rho) {
  const double c = std::cos(at.theta), s = std::sin(at.theta);
  if (kind == SegmentKind::Straight) return {{at.p.x + length * c, at.p.y + length * s}, at.theta};
  const double sigma = kind == SegmentKind::Left ? 1.0 : -1.0;
  const Point centre{at.p.x - sigma * rho * s, at.p.y + sigma * rho * c};
  const double a = sigma * length / rho;
  const Point r = at.p - centre;
  const Point rr{std::cos(a) * r.x - std::sin(a) * r.y, std::sin(a) * r.x + std::cos(a) * r.y};
  return {centre + rr, at.theta + a};
}

SegmentKind letter_kind(char c) {
  return c == 'L' ? SegmentKind::Left : (c == 'R' ? SegmentKind::Right : SegmentKind::Straight);
}

Pose integrate_word(const DubinsPath& path) {
  const std::string word(to_string(path.word));
  Pose at = path.start;
  for (int i = 0; i < 3; ++i) at = integrate(at, letter_kind(word[i]), path.lengths[i], path.rho);
  return at;
}

DubinsWord swap_lr(DubinsWord w) {
  switch (w) {
    case DubinsWord::LSL: return DubinsWord::RSR;
    case DubinsWord::RSR: return DubinsWord::LSL;
    case DubinsWord::LSR: return DubinsWord::RSL;
    case DubinsWord::RSL: return DubinsWord::LSR;
    case DubinsWord::LRL: return DubinsWord::RLR;
    case DubinsWord::RLR: return DubinsWord::LRL;
  }
  return w;
}

// Travelling a path backwards with the heading flipped reverses the letters and swaps L/R.
DubinsWord reversed(DubinsWord w) {
  switch (w) {
    case DubinsWord::LSL: return DubinsWord::RSR;
    case DubinsWord::RSR: return DubinsWord::LSL;
    case DubinsWord::LRL: return DubinsWord::RLR;
    case DubinsWord::RLR: return DubinsWord::LRL;
    default: return w;  // LSR and RSL are their own reversal
  }
}

struct Query {
  Pose from, to;
  double rho;
};

// Random queries of several kinds: near (a few rho), far, large coordinates, tiny rho.
std::vector<Query> random_queries(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::vector<Query> out;
  for (std::size_t i = 0; i < n; ++i) {
    const int kind = static_cast<int>(i % 4);
    const double rho = kind == 3 ? 1e-6 : 127.0 * (0.5 + 0.5 * (u(rng) + 1.0));
    const double box = kind == 1 ? 300.0 * rho : 4.0 * rho;
    const Point offset = kind == 2 ? Point{3.7e6, -1.2e6} : Point{0.0, 0.0};
    Query q;
    q.rho = rho;
    q.from = {offset + Point{box * u(rng), box * u(rng)}, heading(rng)};
    q.to = {offset + Point{box * u(rng), box * u(rng)}, 3.0 * heading(rng)};
    out.push_back(q);
  }
  return out;
}

void expect_valid(const DubinsPath& path, Pose goal, const std::string& what) {
  const double scale = scale_of(path.start, goal, path.rho);
  const double tol = kDubinsEndpointRelative * scale;
  const std::string word(to_string(path.word));
  SCOPED_TRACE(what + " word " + word);
  // Reaches the goal, by the stored end pose, by pose_at and by independent integration.
  for (const Pose end : {path.end, pose_at(path, path.length), integrate_word(path)}) {
    EXPECT_LE(distance(end.p, goal.p), tol);
    EXPECT_LE(heading_error(end.theta, goal.theta), kDubinsEndpointRelative);
  }
  EXPECT_EQ(path.segments[0].start.p, path.start.p);
  EXPECT_EQ(path.segments[0].start.theta, path.start.theta);
  double total = 0.0;
  for (int i = 0; i < 3; ++i) {
    const DubinsSegment& seg = path.segments[i];
    EXPECT_EQ(seg.kind, letter_kind(word[i]));
    EXPECT_GE(seg.length, 0.0);
    EXPECT_EQ(seg.length, path.lengths[i]);
    total += seg.length;
    if (i < 2) {
      EXPECT_EQ(seg.end.p, path.segments[i + 1].start.p);
      EXPECT_EQ(seg.end.theta, path.segments[i + 1].start.theta);
    }
    const Pose end = integrate(seg.start, seg.kind, seg.length, path.rho);
    EXPECT_LE(distance(end.p, seg.end.p), tol);
    EXPECT_NEAR(end.theta, seg.end.theta, kDubinsEndpointRelative);
    EXPECT_NEAR(seg.end.theta - seg.start.theta, seg.sweep, 1e-12 * (1 + std::abs(seg.sweep)));
    if (seg.kind == SegmentKind::Straight) {
      EXPECT_EQ(seg.sweep, 0.0);
      EXPECT_EQ(curvature(seg), 0.0);
      EXPECT_NEAR(distance(seg.start.p, seg.end.p), seg.length, tol);
    } else {
      const double sigma = seg.kind == SegmentKind::Left ? 1.0 : -1.0;
      EXPECT_EQ(seg.radius, path.rho);
      EXPECT_DOUBLE_EQ(curvature(seg), sigma / path.rho);
      EXPECT_NEAR(distance(seg.centre, seg.start.p), path.rho, tol);
      EXPECT_NEAR(distance(seg.centre, seg.end.p), path.rho, tol);
      EXPECT_GE(sigma * seg.sweep, 0.0);
      EXPECT_LT(sigma * seg.sweep, 2 * kPi);
      EXPECT_NEAR(sigma * seg.sweep * path.rho, seg.length, 1e-12 * scale);
    }
  }
  EXPECT_NEAR(total, path.length, 1e-12 * scale);
  EXPECT_EQ(path.end.p, path.segments[2].end.p);
}

double length_or_inf(const std::optional<DubinsPath>& p) {
  return p ? p->length : std::numeric_limits<double>::infinity();
}

}  // namespace

TEST(Dubins, WordNames) {
  EXPECT_EQ(to_string(DubinsWord::LSL), "LSL");
  EXPECT_EQ(to_string(DubinsWord::LSR), "LSR");
  EXPECT_EQ(to_string(DubinsWord::RSL), "RSL");
  EXPECT_EQ(to_string(DubinsWord::RSR), "RSR");
  EXPECT_EQ(to_string(DubinsWord::RLR), "RLR");
  EXPECT_EQ(to_string(DubinsWord::LRL), "LRL");
  EXPECT_EQ(to_string(SegmentKind::Straight), "S");
}

TEST(Dubins, EveryWordReachesTheGoal) {
  int solutions = 0;
  for (const Query& q : random_queries(20000, 1)) {
    for (const DubinsWord w : kAllDubinsWords) {
      const auto path = dubins_path(q.from, q.to, q.rho, w);
      if (!path) continue;
      ++solutions;
      expect_valid(*path, q.to, "random");
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(solutions, 4 * 20000);  // CSC words always exist when the circles are far
}

TEST(Dubins, ShortestIsTheMinimumOverAllWords) {
  for (const Query& q : random_queries(20000, 2)) {
    const DubinsPath best = shortest_dubins(q.from, q.to, q.rho);
    double brute = std::numeric_limits<double>::infinity();
    for (const DubinsWord w : kAllDubinsWords)
      brute = std::min(brute, length_or_inf(dubins_path(q.from, q.to, q.rho, w)));
    ASSERT_EQ(best.length, brute);
    ASSERT_NEAR(shortest_dubins_length(q.from, q.to, q.rho), best.length,
                1e-14 * std::max(q.rho, best.length));
    expect_valid(best, q.to, "shortest");
    if (::testing::Test::HasFailure()) return;
  }
}

// shortest_dubins skips words by a lower bound; at the tolerances (tangent circles, headings
// a snap away from a whole turn) the bound is tightest. The length must be that of solving
// all six words.
TEST(Dubins, ShortestEqualsBruteForceAtTheTolerances) {
  const double rho = 127.0;
  const Pose o{{0, 0}, 0};
  std::vector<Pose> goals;
  for (const double eps : {0.0, 1e-11, -1e-11, 1e-10, -1e-10, 2e-10, -2e-10, 1e-8, -1e-8})
    for (const double phi : {0.0, 2 * kPi, kPi, 0.5 * kPi, 1.5 * kPi})
      for (const Point at : {Point{0, 0}, Point{0, 4 * rho}, Point{0, -4 * rho}, Point{4 * rho, 0},
                             Point{0, 2 * rho}, Point{1000, 0}, Point{2 * rho, 2 * rho}})
        goals.push_back({{at.x + eps * rho, at.y - eps * rho}, phi + eps});
  for (const Pose& goal : goals) {
    const DubinsPath best = shortest_dubins(o, goal, rho);
    double brute = std::numeric_limits<double>::infinity();
    for (const DubinsWord w : kAllDubinsWords)
      brute = std::min(brute, length_or_inf(dubins_path(o, goal, rho, w)));
    SCOPED_TRACE(std::to_string(goal.p.x) + " " + std::to_string(goal.p.y) + " " +
                 std::to_string(goal.theta));
    // Near ties, rho * (t + p + q) and rho t + rho p + rho q may pick words an ulp apart.
    const double ulps = 1e-14 * std::max(rho, brute);
    ASSERT_NEAR(best.length, brute, ulps);
    ASSERT_EQ(length_or_inf(dubins_path(o, goal, rho, best.word)), best.length);
    ASSERT_NEAR(shortest_dubins_length(o, goal, rho), brute, ulps);
    expect_valid(best, goal, "at the tolerances");
  }
}

TEST(Dubins, AllPathsAreThoseOfEachWord) {
  for (const Query& q : random_queries(5000, 9)) {
    const std::vector<DubinsPath> all = all_dubins_paths(q.from, q.to, q.rho);
    std::size_t k = 0;
    for (const DubinsWord w : kAllDubinsWords) {
      const auto one = dubins_path(q.from, q.to, q.rho, w);
      if (!one) continue;
      ASSERT_LT(k, all.size());
      const DubinsPath& p = all[k++];
      ASSERT_EQ(p.word, w);
      ASSERT_EQ(p.length, one->length);
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(p.segments[i].end.p, one->segments[i].end.p);
        ASSERT_EQ(p.segments[i].end.theta, one->segments[i].end.theta);
        ASSERT_EQ(p.segments[i].centre, one->segments[i].centre);
      }
    }
    ASSERT_EQ(k, all.size());
  }
}

// The candidates' order and filters are decided on unbuilt solutions: they must carry the
// very doubles the built paths would, in the order a sort of the built paths gives.
TEST(Dubins, SolutionsAreTheBuiltPathsSortedByLength) {
  for (const Query& q : random_queries(5000, 11)) {
    std::vector<DubinsPath> all = all_dubins_paths(q.from, q.to, q.rho);
    std::stable_sort(all.begin(), all.end(), [](const DubinsPath& a, const DubinsPath& b) { return a.length < b.length; });
    const DubinsSolutions sols = dubins_solutions_by_length(q.from, q.to, q.rho);
    ASSERT_EQ(sols.count, all.size());
    for (std::size_t k = 0; k < all.size(); ++k) {
      const DubinsSolution& s = sols.words[k];
      ASSERT_EQ(s.word, all[k].word);
      ASSERT_EQ(s.length, all[k].length);
      double turn = 0.0;
      for (const DubinsSegment& seg : all[k].segments) turn += std::abs(seg.sweep);
      ASSERT_EQ(s.turn, turn);
      const DubinsPath built = dubins_build(q.from, q.rho, s);
      // From the start's sine and cosine, as the link search builds its words: the same path.
      const DubinsPath from_trig = dubins_build(TrigPose(q.from), q.rho, s);
      ASSERT_EQ(built.length, all[k].length);
      ASSERT_EQ(from_trig.length, all[k].length);
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(built.segments[i].end.p, all[k].segments[i].end.p);
        ASSERT_EQ(built.segments[i].end.theta, all[k].segments[i].end.theta);
        ASSERT_EQ(from_trig.segments[i].start.p, all[k].segments[i].start.p);
        ASSERT_EQ(from_trig.segments[i].end.p, all[k].segments[i].end.p);
        ASSERT_EQ(from_trig.segments[i].end.theta, all[k].segments[i].end.theta);
        ASSERT_EQ(from_trig.segments[i].centre, all[k].segments[i].centre);
      }
    }
  }
}

// visit_samples hands out sample()'s poses in order and stops where the visitor says.
// Near poses (as the S passes pair them), unwrapped headings, and the poses at the
// tolerances where words change form or turn exactly pi.
std::vector<Query> turn_queries() {
  std::vector<Query> out;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < 20000; ++i) {
    const double rho = 127.0;
    const double box = (i % 3 == 0 ? 0.5 : (i % 3 == 1 ? 2.5 : 6.0)) * rho;
    const double wind = i % 5 == 0 ? 40.0 : 1.0;  // unwrapped headings, as curves give them
    out.push_back({{{box * u(rng), box * u(rng)}, wind * kPi * u(rng)},
                   {{box * u(rng), box * u(rng)}, wind * kPi * u(rng)},
                   rho});
  }
  const double rho = 127.0;
  for (const double eps : {0.0, 1e-11, -1e-11, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5})
    for (const double phi : {0.0, 2 * kPi, kPi, -kPi, 0.5 * kPi, 1.5 * kPi, 0.25 * kPi})
      for (const Point at : {Point{0, 0}, Point{0, 2 * rho}, Point{0, -2 * rho}, Point{0, 4 * rho},
                             Point{2 * rho, 0}, Point{rho, rho}, Point{rho, -rho}, Point{0.5 * rho, 0},
                             Point{0, 0.001 * rho}, Point{2 * rho, 2 * rho}, Point{-rho, 0}})
        out.push_back({{{0, 0}, 0}, {{at.x + eps * rho, at.y - eps * rho}, phi + eps}, rho});
  return out;
}

double turn_of(const DubinsPath& p) {
  double turn = 0.0;
  for (const DubinsSegment& seg : p.segments) turn += std::abs(seg.sweep);
  return turn;
}

// A word dubins_turn_beyond_pi excludes either does not connect the poses or turns more than
// pi; and it excludes most words of near poses, or the S passes would solve them all.
TEST(Dubins, TurnBeyondPiExcludesOnlyWordsTurningMore) {
  std::size_t excluded = 0, words = 0;
  for (const Query& q : turn_queries()) {
    const unsigned mask = dubins_turn_beyond_pi(TrigPose(q.from), TrigPose(q.to), q.rho);
    for (std::size_t i = 0; i < kAllDubinsWords.size(); ++i) {
      ++words;
      if (!(mask & (1u << i))) continue;
      ++excluded;
      const auto p = dubins_path(q.from, q.to, q.rho, kAllDubinsWords[i]);
      if (!p) continue;
      ASSERT_GT(turn_of(*p), kPi) << to_string(kAllDubinsWords[i]) << " from " << q.from.p.x << " "
                                  << q.from.p.y << " " << q.from.theta << " to " << q.to.p.x << " "
                                  << q.to.p.y << " " << q.to.theta;
    }
  }
  EXPECT_GT(excluded, words / 2);
}

// Far, huge or invalid inputs are not decided (0), so the solver still judges them.
TEST(Dubins, TurnBeyondPiLeavesWhatItCannotDecide) {
  const TrigPose o(Pose{{0, 0}, 0});
  EXPECT_EQ(dubins_turn_beyond_pi(o, TrigPose(Pose{{1e9, 0}, kPi}), 1.0), 0u);
  EXPECT_EQ(dubins_turn_beyond_pi(o, TrigPose(Pose{{0.1, 0}, 1e5}), 1.0), 0u);
  EXPECT_EQ(dubins_turn_beyond_pi(o, TrigPose(Pose{{0.1, 0}, kPi}), 0.0), 0u);
  EXPECT_EQ(dubins_turn_beyond_pi(o, TrigPose(Pose{{NAN, 0}, kPi}), 1.0), 0u);
  EXPECT_THROW(dubins_solutions_within_turn(o, TrigPose(Pose{{NAN, 0}, kPi}), 1.0, kPi), std::invalid_argument);
  // Behind the start, facing back: every word turns more than pi.
  EXPECT_EQ(dubins_turn_beyond_pi(o, TrigPose(Pose{{-0.1, 0}, kPi}), 1.0), 0x3fu);
}

// The S passes order and filter candidates by these: the very solutions, in the very order,
// of dubins_solutions_by_length filtered by turn.
TEST(Dubins, SolutionsWithinTurnAreTheSolutionsFiltered) {
  for (const Query& q : turn_queries())
    for (const double max_turn : {kPi, 2.0, 0.5, 2 * kPi, double{INFINITY}}) {
      const DubinsSolutions all = dubins_solutions_by_length(q.from, q.to, q.rho);
      const DubinsSolutions within = dubins_solutions_within_turn(TrigPose(q.from), TrigPose(q.to), q.rho, max_turn);
      std::size_t k = 0;
      for (const DubinsSolution& s : all) {
        if (!(s.turn <= max_turn)) continue;
        ASSERT_LT(k, within.count);
        const DubinsSolution& w = within.words[k++];
        ASSERT_EQ(w.word, s.word);
        ASSERT_EQ(w.length, s.length);
        ASSERT_EQ(w.turn, s.turn);
        for (int i = 0; i < 3; ++i) ASSERT_EQ(w.normalized[i], s.normalized[i]);
      }
      ASSERT_EQ(k, within.count);
    }
}

TEST(Dubins, VisitSamplesIsSampleOneAtATime) {
  for (const Query& q : random_queries(200, 12)) {
    const DubinsPath p = shortest_dubins(q.from, q.to, q.rho);
    const std::vector<Pose> all = sample(p, 0.3 * q.rho, 0.01 * q.rho);
    std::vector<Pose> seen;
    const std::size_t stop = all.size() / 2;
    const bool finished = visit_samples(p, 0.3 * q.rho, 0.01 * q.rho, [&](const Pose& x) {
      seen.push_back(x);
      return seen.size() <= stop;
    });
    ASSERT_FALSE(finished);
    ASSERT_EQ(seen.size(), stop + 1);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      ASSERT_EQ(seen[k].p, all[k].p);
      ASSERT_EQ(seen[k].theta, all[k].theta);
    }
  }
}

TEST(Dubins, PathSamplesAreSampleByIndex) {
  for (const Query& q : random_queries(200, 13))
    for (const double tol : {0.01 * q.rho, static_cast<double>(INFINITY)}) {
      const DubinsPath p = shortest_dubins(q.from, q.to, q.rho);
      const std::vector<Pose> all = sample(p, 0.3 * q.rho, tol);
      const PathSamples lazy(p, 0.3 * q.rho, tol);
      ASSERT_EQ(lazy.size(), all.size());
      double arc = 0.0;
      for (std::size_t k = 0; k < all.size(); ++k) {
        ASSERT_EQ(lazy.pose(k).p, all[k].p);  // the same doubles, whichever order they are made in
        ASSERT_EQ(lazy.pose(k).theta, all[k].theta);
        if (k > 0) arc += std::hypot(all[k].p.x - all[k - 1].p.x, all[k].p.y - all[k - 1].p.y);
        ASSERT_LE(arc, lazy.arc(k) + 1e-9 * (1.0 + p.length));  // chords are no longer than arcs
      }
      ASSERT_NEAR(lazy.arc(all.size() - 1), p.length, 1e-9 * (1.0 + p.length));
    }
}

// PathSamples keeps each segment's start sine and cosine once a pose of it is made: poses
// asked for in any order, and from paths whose segments start at other headings, are still
// sample()'s. Arc lengths never decrease, which the waste test's search for the last sample
// a disc holds relies on (waste_map.cpp, first_beyond).
TEST(Dubins, PathSamplesInAnyOrderAreSampleAndTheirArcsNeverDecrease) {
  std::mt19937_64 rng(17);
  std::size_t paths = 0;
  for (const Query& q : random_queries(300, 19))
    for (const double tol : {0.002 * q.rho, 0.05 * q.rho, static_cast<double>(INFINITY)}) {
      const DubinsPath p = shortest_dubins(q.from, q.to, q.rho);
      const std::vector<Pose> all = sample(p, 0.1 * q.rho, tol);
      const PathSamples lazy(p, 0.1 * q.rho, tol);
      ASSERT_EQ(lazy.size(), all.size());
      std::vector<std::size_t> order(all.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;  // last segment first
      if (++paths % 2 == 0) std::shuffle(order.begin(), order.end(), rng);
      for (const std::size_t k : order) {
        ASSERT_EQ(lazy.pose(k).p, all[k].p) << k;
        ASSERT_EQ(lazy.pose(k).theta, all[k].theta) << k;
      }
      for (std::size_t k = 1; k < all.size(); ++k) ASSERT_LE(lazy.arc(k - 1), lazy.arc(k)) << k;
    }
}

TEST(Dubins, RigidMotionAndScaleInvariance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Query& q : random_queries(8000, 4)) {
    if (q.rho < 1e-3 || std::abs(q.from.p.x) > 1e5) continue;  // covered elsewhere
    const double ref = shortest_dubins_length(q.from, q.to, q.rho);
    // Rotation about the origin plus translation.
    const double a = kPi * u(rng);
    const Point t{500 * u(rng), 500 * u(rng)};
    auto move = [&](Pose p) {
      return Pose{Point{std::cos(a) * p.p.x - std::sin(a) * p.p.y,
                        std::sin(a) * p.p.x + std::cos(a) * p.p.y} + t,
                  p.theta + a};
    };
    const double moved = shortest_dubins_length(move(q.from), move(q.to), q.rho);
    EXPECT_NEAR(moved, ref, kDubinsLengthRelative * std::max(ref, q.rho));
    for (const double k : {1e-3, 7.5, 1e3}) {
      auto scale = [&](Pose p) { return Pose{k * p.p, p.theta}; };
      const double scaled = shortest_dubins_length(scale(q.from), scale(q.to), k * q.rho);
      EXPECT_NEAR(scaled, k * ref, kDubinsLengthRelative * k * std::max(ref, q.rho));
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Dubins, MirrorAboutXAxisSwapsLeftAndRight) {
  auto mirror = [](Pose p) { return Pose{{p.p.x, -p.p.y}, -p.theta}; };
  for (const Query& q : random_queries(8000, 5)) {
    for (const DubinsWord w : kAllDubinsWords) {
      const auto a = dubins_path(q.from, q.to, q.rho, w);
      const auto b = dubins_path(mirror(q.from), mirror(q.to), q.rho, swap_lr(w));
      ASSERT_EQ(a.has_value(), b.has_value()) << to_string(w);
      if (!a) continue;
      const double tol = 1e-12 * scale_of(q.from, q.to, q.rho);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(a->lengths[i], b->lengths[i], tol);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a->segments[i].sweep, -b->segments[i].sweep, 1e-12);
        EXPECT_NEAR(a->segments[i].end.p.y, -b->segments[i].end.p.y, tol);
      }
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Dubins, ReversedPathHasReversedWord) {
  auto flip = [](Pose p) { return Pose{p.p, p.theta + kPi}; };
  for (const Query& q : random_queries(8000, 6)) {
    const double scale = scale_of(q.from, q.to, q.rho);
    for (const DubinsWord w : kAllDubinsWords) {
      const auto a = dubins_path(q.from, q.to, q.rho, w);
      const auto b = dubins_path(flip(q.to), flip(q.from), q.rho, reversed(w));
      // Feasibility may differ only at a tangency, where both are at the contact limit.
      if (a.has_value() != b.has_value()) continue;
      if (!a) continue;
      EXPECT_NEAR(a->length, b->length, 1e-9 * scale) << to_string(w);
      EXPECT_NEAR(a->lengths[0], b->lengths[2], 1e-9 * scale) << to_string(w);
    }
    EXPECT_NEAR(shortest_dubins_length(q.from, q.to, q.rho),
                shortest_dubins_length(flip(q.to), flip(q.from), q.rho), 1e-9 * scale);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Dubins, DegenerateCases) {
  const double rho = 127.0;
  const Pose o{{0, 0}, 0};
  // Coincident poses, also with the heading a whole turn or a rounding error away.
  for (const double dtheta : {0.0, 2 * kPi, -2 * kPi, 1e-14, -1e-14, 2 * kPi - 1e-13, 4 * kPi}) {
    const DubinsPath p = shortest_dubins(o, {{0, 0}, dtheta}, rho);
    EXPECT_NEAR(p.length, 0.0, 1e-9) << dtheta;
    expect_valid(p, {{0, 0}, dtheta}, "coincident");
  }
  // Straight ahead, with headings near 0 and 2*pi.
  for (const double th : {0.0, 1e-15, -1e-15, 2 * kPi - 1e-15}) {
    const DubinsPath p = shortest_dubins(o, {{1000, 0}, th}, rho);
    EXPECT_NEAR(p.length, 1000, 1e-9);
    expect_valid(p, {{1000, 0}, th}, "ahead");
  }
  // Exactly a diameter apart: a half turn left or right.
  for (const double side : {1.0, -1.0}) {
    const Pose goal{{0, side * 2 * rho}, kPi};
    const DubinsPath p = shortest_dubins(o, goal, rho);
    EXPECT_NEAR(p.length, kPi * rho, 1e-9 * rho);
    expect_valid(p, goal, "diameter");
    for (const DubinsWord w : kAllDubinsWords)
      if (const auto q = dubins_path(o, goal, rho, w)) expect_valid(*q, goal, "diameter");
  }
  // The inner-tangent words at their contact limit: circles exactly 2 rho apart.
  {
    const Pose goal{{0, 4 * rho}, 0};  // LSR: left half turn, then right half turn
    const auto p = dubins_path(o, goal, rho, DubinsWord::LSR);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->lengths[1], 0.0, 1e-9);
    EXPECT_NEAR(p->length, 2 * kPi * rho, 1e-9 * rho);
    expect_valid(*p, goal, "LSR contact");
  }
  // CCC at its limit: the outer circles exactly 4 rho apart.
  {
    const Pose goal{{4 * rho, 0}, 0};  // quarter turn, half turn, quarter turn
    for (const DubinsWord w : {DubinsWord::LRL, DubinsWord::RLR}) {
      const auto p = dubins_path(o, goal, rho, w);
      ASSERT_TRUE(p.has_value()) << to_string(w);
      EXPECT_NEAR(p->length, 2 * kPi * rho, 1e-9 * rho);
      expect_valid(*p, goal, "CCC contact");
    }
  }
  // Same position, opposite heading: no single arc does it.
  {
    const DubinsPath p = shortest_dubins(o, {{0, 0}, kPi}, rho);
    EXPECT_GT(p.length, kPi * rho);
    expect_valid(p, {{0, 0}, kPi}, "turn on the spot");
  }
}

TEST(Dubins, OmplIssue123CaseIsLRL) {
  // (0,0,pi/2) to (1,0,-pi/2), rho 1: the optimal path is LRL, t = q = acos(3/4), middle
  // arc pi + 2 acos(3/4), as worked out by hand from the circle centres.
  const Pose goal{{1, 0}, -kPi / 2};
  const DubinsPath p = shortest_dubins({{0, 0}, kPi / 2}, goal, 1.0);
  EXPECT_EQ(p.word, DubinsWord::LRL);
  EXPECT_NEAR(p.length, kPi + 4 * std::acos(0.75), 1e-12);
  expect_valid(p, goal, "issue 123");
}

TEST(Dubins, LargeCoordinatesAndTinyRadius) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double rho = 50.0;
    // Offsets that are exact in double, so both queries describe the same geometry.
    const Point off{std::ldexp(1.0, 22) * 3, -std::ldexp(1.0, 21) * 5};
    const Pose a{{std::round(200 * u(rng)), std::round(200 * u(rng))}, kPi * u(rng)};
    const Pose b{{std::round(200 * u(rng)), std::round(200 * u(rng))}, kPi * u(rng)};
    const double near = shortest_dubins_length(a, b, rho);
    const Pose fa{a.p + off, a.theta}, fb{b.p + off, b.theta};
    const DubinsPath far = shortest_dubins(fa, fb, rho);
    EXPECT_NEAR(far.length, near, 1e-12 * std::max(near, rho));
    expect_valid(far, fb, "large coordinates");
    // Tiny radius: the path is the straight distance plus at most a few turns of rho.
    const double tiny = 1e-7;
    const DubinsPath t = shortest_dubins(a, b, tiny);
    EXPECT_GE(t.length, distance(a.p, b.p) - 1e-9);
    EXPECT_LE(t.length, distance(a.p, b.p) + 4 * kPi * tiny);
    expect_valid(t, b, "tiny rho");
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Dubins, UnwrappedHeadingsAreKeptContinuous) {
  const Pose from{{10, 20}, 1000.3};
  const Pose to{{300, -40}, -77.1};
  const DubinsPath p = shortest_dubins(from, to, 40.0);
  expect_valid(p, to, "unwrapped");
  EXPECT_EQ(pose_at(p, 0).theta, 1000.3);
  EXPECT_LT(std::abs(p.end.theta - from.theta), 4 * kPi);
}

TEST(Dubins, RejectsBadInput) {
  const Pose o{{0, 0}, 0};
  EXPECT_THROW(shortest_dubins(o, o, 0.0), std::invalid_argument);
  EXPECT_THROW(shortest_dubins(o, o, -1.0), std::invalid_argument);
  EXPECT_THROW(shortest_dubins(o, o, std::nan("")), std::invalid_argument);
  EXPECT_THROW(shortest_dubins_length(o, {{std::nan(""), 0}, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(dubins_path(o, {{0, 0}, INFINITY}, 1.0, DubinsWord::LSL), std::invalid_argument);
  const DubinsPath p = shortest_dubins(o, {{100, 0}, 1}, 10);
  EXPECT_THROW(sample(p, 0.0), std::invalid_argument);
  EXPECT_THROW(sample(p, 1.0, 0.0), std::invalid_argument);
}

TEST(Dubins, PoseAtIsContinuous) {
  for (const Query& q : random_queries(400, 8)) {
    if (q.rho < 1e-3) continue;
    const DubinsPath p = shortest_dubins(q.from, q.to, q.rho);
    const double tol = kDubinsEndpointRelative * scale_of(q.from, q.to, q.rho);
    EXPECT_EQ(pose_at(p, -1).p, p.start.p);
    EXPECT_LE(distance(pose_at(p, p.length + 1).p, q.to.p), tol);
    const int n = 500;
    Pose prev = pose_at(p, 0);
    for (int k = 1; k <= n; ++k) {
      const double ds = p.length / n;
      const Pose cur = pose_at(p, p.length * k / n);
      EXPECT_LE(distance(prev.p, cur.p), ds + tol);
      EXPECT_LE(std::abs(cur.theta - prev.theta), ds / q.rho + 1e-12);
      prev = cur;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Dubins, SampleRespectsStepAndChordTolerance) {
  for (const Query& q : random_queries(400, 9)) {
    if (q.rho < 1e-3 || std::abs(q.from.p.x) > 1e5) continue;
    const DubinsPath p = shortest_dubins(q.from, q.to, q.rho);
    const double step = q.rho / 3, chord = 0.01;
    const std::vector<Pose> pts = sample(p, step, chord);
    ASSERT_GE(pts.size(), 2u);
    EXPECT_EQ(pts.front().p, p.start.p);
    EXPECT_EQ(pts.back().p, p.end.p);
    EXPECT_EQ(pts.back().theta, p.end.theta);
    const double max_turn = 2 * std::acos(1 - chord / q.rho);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      EXPECT_LE(distance(pts[i - 1].p, pts[i].p), step * (1 + 1e-12));
      const double turn = std::abs(pts[i].theta - pts[i - 1].theta);
      EXPECT_LE(turn, max_turn * (1 + 1e-9));
      // Sagitta of the chord over that turn.
      EXPECT_LE(q.rho * (1 - std::cos(turn / 2)), chord * (1 + 1e-6));
      EXPECT_GT(distance(pts[i - 1].p, pts[i].p) + turn, 0.0);  // no repeated poses
    }
    if (::testing::Test::HasFailure()) return;
  }
  const DubinsPath zero = shortest_dubins({{5, 5}, 1}, {{5, 5}, 1}, 10);
  EXPECT_EQ(sample(zero, 1.0).size(), 1u);
}
