#include "geometry/chain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/ring.hpp"

using namespace kerf::geometry;

namespace {
std::vector<Piece> square_edges() {
  return {{{{0, 0}, {10, 0}}, "e1"}, {{{10, 0}, {10, 10}}, "e2"},
          {{{10, 10}, {0, 10}}, "e3"}, {{{0, 10}, {0, 0}}, "e4"}};
}
}  // namespace

TEST(Chain, OrderAndDirectionDoNotMatter) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    auto pieces = square_edges();
    std::shuffle(pieces.begin(), pieces.end(), rng);
    for (Piece& p : pieces)
      if (rng() % 2) std::reverse(p.points.begin(), p.points.end());
    const auto loops = chain_pieces(pieces, 0.01);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].points.size(), 4u);
    EXPECT_NEAR(std::abs(signed_area(loops[0].points)), 100.0, 1e-12);
  }
}

TEST(Chain, GapsWithinToleranceClose) {
  auto pieces = square_edges();
  pieces[1].points[0].x += 0.004;
  EXPECT_EQ(chain_pieces(pieces, 0.01).size(), 1u);
}

TEST(Chain, OpenChainListsBothEnds) {
  auto pieces = square_edges();
  pieces.erase(pieces.begin() + 2);
  try {
    chain_pieces(pieces, 0.01);
    FAIL() << "expected OpenChainError";
  } catch (const OpenChainError& e) {
    ASSERT_EQ(e.ends().size(), 2u);
    std::vector<Point> at{e.ends()[0].at, e.ends()[1].at};
    EXPECT_TRUE(std::count(at.begin(), at.end(), Point{10, 10}) == 1);
    EXPECT_TRUE(std::count(at.begin(), at.end(), Point{0, 10}) == 1);
    EXPECT_NE(std::string(e.what()).find("(10, 10)"), std::string::npos);
  }
}

TEST(Chain, ClosedPiecesAndSeveralLoops) {
  std::vector<Piece> pieces = square_edges();
  for (Piece& p : pieces)
    for (Point& q : p.points) q = q + Point{100, 0};
  pieces.push_back({{{0, 0}, {5, 0}, {5, 5}, {0, 0}}, "closed triangle"});
  const auto loops = chain_pieces(pieces, 0.01);
  EXPECT_EQ(loops.size(), 2u);
}

// Many loops cut into pieces, shuffled, some reversed, the shared ends moved apart by up to a
// third of the tolerance (so that they fall in different cells of the end index, which then
// grows its table): each loop comes back whole, its vertices in order one way or the other.
TEST(Chain, ManyShuffledLoopsComeBackWhole) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.0033, 0.0033);
  constexpr double kTol = 0.01;
  constexpr int kLoops = 300;
  std::vector<std::vector<Point>> rings;
  std::vector<Piece> pieces;
  for (int l = 0; l < kLoops; ++l) {
    const int n = 3 + static_cast<int>(rng() % 40);
    std::vector<Point> ring;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.141592653589793 * i / n;
      ring.push_back({(l % 20) * 50 + 20 * std::cos(a), (l / 20) * 50 + 20 * std::sin(a)});
    }
    // Pieces of 1 to 4 edges; each piece's start is a copy of the last one's end, moved.
    for (int i = 0; i < n;) {
      const int edges = std::min(n - i, 1 + static_cast<int>(rng() % 4));
      Piece p{{}, "loop " + std::to_string(l)};
      for (int k = 0; k <= edges; ++k) p.points.push_back(ring[(i + k) % n]);
      p.points.front() = p.points.front() + Point{jitter(rng), jitter(rng)};
      if (rng() % 2) std::reverse(p.points.begin(), p.points.end());
      pieces.push_back(std::move(p));
      i += edges;
    }
    rings.push_back(std::move(ring));
  }
  std::shuffle(pieces.begin(), pieces.end(), rng);
  const std::vector<SourceLoop> loops = chain_pieces(pieces, kTol);
  ASSERT_EQ(loops.size(), static_cast<size_t>(kLoops));
  for (const SourceLoop& loop : loops) {
    // The ring whose centre is nearest, then its vertices in cyclic order, either way.
    const Point c = loop.points.front();
    const auto& ring = *std::min_element(rings.begin(), rings.end(), [&](const auto& a, const auto& b) {
      return distance(a.front() - Point{20, 0}, c) < distance(b.front() - Point{20, 0}, c);
    });
    ASSERT_EQ(loop.points.size(), ring.size()) << loop.origin;
    const auto start = std::min_element(ring.begin(), ring.end(), [&](Point a, Point b) {
      return distance(a, c) < distance(b, c);
    }) - ring.begin();
    const size_t n = ring.size();
    const bool forward = distance(loop.points[1], ring[(start + 1) % n]) <= kTol;
    for (size_t i = 0; i < n; ++i) {
      const Point want = ring[forward ? (start + i) % n : (start + n - i) % n];
      ASSERT_LE(distance(loop.points[i], want), kTol) << loop.origin << ", vertex " << i;
    }
  }
}
