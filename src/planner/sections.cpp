#include "planner/sections.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/invariant.hpp"
#include "planner/closure.hpp"
#include "planner/tuning.hpp"
#include "planner/validate.hpp"

namespace kerf::planner {

using geometry::Point;

geometry::Pose leaving_pose(const Sample& s, int dir) {
  return {s.p, dir > 0 ? s.theta_out : s.theta_in + std::numbers::pi};
}

geometry::Pose arriving_pose(const Sample& s, int dir) {
  return {s.p, dir > 0 ? s.theta_in : s.theta_out + std::numbers::pi};
}

double auto_step(const PlannerConfig& cfg, double perimeter) {
  if (cfg.sample_step > 0) return cfg.sample_step;
  return std::clamp(std::min(cfg.rmin / tuning::kStepsPerRmin, perimeter / tuning::kMinSamplesPerLoop),
                    tuning::kMinStepMm, tuning::kMaxStepMm);
}

namespace {

// The corner-free stretch round s (not a corner): the nearest corners before and after it,
// unwrapped; infinite when the loop has none.
struct CornerGap {
  double lo = -INFINITY, hi = INFINITY;
};

CornerGap corner_gap(const std::vector<double>& corners, double L, double s) {
  if (corners.empty()) return {};
  const auto after = std::upper_bound(corners.begin(), corners.end(), s);
  const auto from = std::lower_bound(corners.begin(), corners.end(), s);
  return {from != corners.begin() ? *std::prev(from) : corners.back() - L,
          after != corners.end() ? *after : corners.front() + L};
}

// A sample's heading at the edge under `at`: the curve's own (`own`) where that edge is at
// least `span` long; a shorter edge's direction is tilted by the drawing's rounding over its
// length (a 3 um edge written to 0.1 um, by up to 2 degrees), so there the chord's over
// [a, b] (at most span long, no corner inside), tilted by the rounding over the chord.
double measured_heading(const Curve& c, double at, double a, double b, double span, double own) {
  if (c.edge_length_at(at) >= span || !(b > a)) return own;
  return c.chord_heading(a, b);
}

// Uniform samples `step` apart plus every corner exactly, so corners are reached, not cut
// across; positions, headings and curvature from the curve model, headings taken over at
// least `span` of drawing.
std::vector<Sample> place_samples(const Curve& curve, double step, size_t m, double span) {
  const double L = curve.length();
  std::vector<Sample> samples;
  std::vector<double> at(m);
  for (size_t k = 0; k < m; ++k) at[k] = step * static_cast<double>(k);
  std::vector<double> corners = curve.corner_positions();
  std::vector<double> all;
  all.reserve(m + corners.size());
  std::merge(at.begin(), at.end(), corners.begin(), corners.end(), std::back_inserter(all));
  const double tiny = 1e-6 * step;
  for (size_t k = 0; k < all.size(); ++k) {
    const double s = all[k];
    const bool is_corner = std::binary_search(corners.begin(), corners.end(), s);
    if (!samples.empty() && s - samples.back().s < 0.25 * step) {
      // A uniform sample right next to a corner adds nothing but a sliver: keep the corner.
      if (!is_corner || samples.back().corner) continue;
      samples.pop_back();
    }
    Sample smp;
    smp.s = s;
    smp.p = curve.point_at(s);
    smp.corner = is_corner;
    // Window of half a step each side: the turning a path through these samples must make;
    // a corner's own turn stays out of its neighbours' windows (it is the corner's alone).
    if (is_corner) {  // the headings of the edges meeting there
      smp.kappa = curve.curvature_at(s, 0.5 * step);
      smp.theta_in = curve.heading_at(s - tiny);
      smp.theta_out = curve.heading_at(s + tiny);
    } else {
      double wl = 0.5 * step, wr = 0.5 * step;
      auto it = std::upper_bound(corners.begin(), corners.end(), s);
      if (it != corners.end()) wr = std::min(wr, 0.999 * (*it - s));
      else if (!corners.empty()) wr = std::min(wr, 0.999 * (corners.front() + L - s));
      if (it != corners.begin()) wl = std::min(wl, 0.999 * (s - *std::prev(it)));
      else if (!corners.empty()) wl = std::min(wl, 0.999 * (s + L - corners.back()));
      // Centred on x (on a circle, the chord's heading is the middle's), short of corners.
      const CornerGap gap = corner_gap(corners, L, s);
      auto heading = [&](double x) {
        const double half = std::min({0.5 * span, x - gap.lo, gap.hi - x});
        return measured_heading(curve, x, x - half, x + half, span, curve.heading_at(x));
      };
      smp.kappa = (heading(s + wr) - heading(s - wl)) / std::max(wl + wr, 1e-12);
      smp.theta_in = smp.theta_out = heading(s);
    }
    samples.push_back(smp);
  }
  // The last sample may crowd the first (the loop closes).
  if (samples.size() > 1 && L - samples.back().s < 0.25 * step && !samples.back().corner)
    samples.pop_back();
  return samples;
}

// A path through the samples turns between neighbours by the heading change of each
// stretch; a sample is as tight as the tighter of its two stretches, so a followed section
// never turns tighter than its classification promises.
void tighten_to_stretches(std::vector<Sample>& samples, double L) {
  const size_t n = samples.size();
  std::vector<double> seg(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t j = (k + 1) % n;
    const double ds = j == 0 ? L - samples[k].s + samples[0].s : samples[j].s - samples[k].s;
    const double dth = std::remainder(samples[j].theta_in - samples[k].theta_out, 2.0 * std::numbers::pi);
    seg[k] = ds > 0 ? dth / ds : 0.0;
  }
  for (size_t k = 0; k < n; ++k) {
    const double a = seg[(k + n - 1) % n], b = seg[k];
    const double worst = std::abs(a) > std::abs(b) ? a : b;
    if (std::abs(worst) > std::abs(samples[k].kappa)) samples[k].kappa = worst;
  }
}

// Tight (1) or loose (0) per sample, with hysteresis: tight below Rmin, loose above
// Rmin * kHysteresis; in between a sample keeps its predecessor's class, so noise near Rmin
// makes no slivers.
std::vector<int> tight_classes(const std::vector<Sample>& samples, const PlannerConfig& cfg) {
  const size_t n = samples.size();
  const double k_tight = 1.0 / cfg.rmin;
  const double k_loose = 1.0 / (cfg.rmin * tuning::kHysteresis);
  std::vector<int> tight(n, -1);
  for (size_t k = 0; k < n; ++k) {
    const double ak = std::abs(samples[k].kappa);
    if (samples[k].corner || ak > k_tight) tight[k] = 1;
    else if (ak < k_loose) tight[k] = 0;
  }
  // Fill undecided samples from the nearest decided predecessor (cyclic).
  size_t start = n;
  for (size_t k = 0; k < n; ++k) if (tight[k] >= 0) { start = k; break; }
  if (start == n) std::fill(tight.begin(), tight.end(), 0);
  else
    for (size_t i = 1; i <= n; ++i) {
      const size_t k = (start + i) % n, p = (k + n - 1) % n;
      if (tight[k] < 0) tight[k] = tight[p];
    }

  return tight;
}

// Clears every cyclic run of set samples shorter than min_len (mm along the curve), unless
// the run is the whole loop.
template <class IsSet, class Clear>
void drop_short_runs(const std::vector<Sample>& samples, double loop_length, IsSet is_set, Clear clear, double min_len) {
  const size_t n = samples.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t p = (k + n - 1) % n;
    if (!is_set(k) || is_set(p)) continue;
    size_t e = k;
    size_t count = 1;
    while (count < n && is_set((e + 1) % n)) {
      e = (e + 1) % n;
      ++count;
    }
    if (count == n) return;
    const double len = std::fmod(samples[e].s - samples[k].s + loop_length, loop_length);
    if (len < min_len)
      for (size_t i = 0, q = k; i < count; ++i, q = (q + 1) % n) clear(q);
  }
}

// Runs of equal type, cyclic.
std::vector<LoopSections::Run> group_runs(const std::vector<Sample>& samples) {
  std::vector<LoopSections::Run> runs;
  const size_t n = samples.size();
  size_t first_break = n;
  for (size_t k = 0; k < n; ++k)
    if (samples[k].type != samples[(k + n - 1) % n].type) { first_break = k; break; }
  if (first_break == n) {
    runs.push_back({0, n - 1, samples[0].type});
    return runs;
  }
  for (size_t i = 0; i < n;) {
    const size_t k = (first_break + i) % n;
    size_t len = 1;
    while (len < n && samples[(k + len) % n].type == samples[k].type) ++len;
    runs.push_back({k, (k + len - 1) % n, samples[k].type});
    i += len;
  }
  return runs;
}

}  // namespace

LoopSections make_sections(const Curve& curve, const WasteMap& waste, const PlannerConfig& cfg,
                           bool is_hole) {
  LoopSections out;
  const double L = curve.length();
  const double h = auto_step(cfg, L);
  const size_t m = std::max<size_t>(tuning::kMinSamples, static_cast<size_t>(std::ceil(L / h)));
  out.step = L / static_cast<double>(m);
  out.samples = place_samples(curve, out.step, m, tuning::kHeadingSpanCoverageTols * cfg.coverage_tol);
  std::vector<Sample>& samples = out.samples;
  tighten_to_stretches(samples, L);
  find_closure(samples, waste, cfg, is_hole);
  std::vector<int> tight = tight_classes(samples, cfg);
  // Short on-closure runs between inner stretches are noise at a tangency: drop them
  // (conservative: inner points are never claimed reorientable).
  drop_short_runs(samples, L, [&](size_t k) { return samples[k].on_closure; },
                  [&](size_t k) { samples[k].on_closure = false; }, cfg.min_section);
  // Short loose stretches between tight ones cannot be followed anyway.
  drop_short_runs(samples, L, [&](size_t k) { return tight[k] == 0; }, [&](size_t k) { tight[k] = 1; },
                  cfg.min_section);
  for (size_t k = 0; k < samples.size(); ++k) {
    const bool on = samples[k].on_closure, t = tight[k] == 1;
    samples[k].type = on ? (t ? SectionType::C : SectionType::O) : (t ? SectionType::S : SectionType::I);
  }
  out.runs = group_runs(samples);
  if constexpr (kInvariantsOn) validate_sections(out, L, cfg.rmin);
  return out;
}

}  // namespace kerf::planner
