#include "planner/sections.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "planner/tuning.hpp"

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
  return std::clamp(std::min(cfg.rmin / 50.0, perimeter / 64.0), 0.2, 10.0);
}

namespace {

Point right_normal(double theta) { return {std::sin(theta), -std::cos(theta)}; }

// A disc of radius r centred at c lies in waste: its centre is in waste and no boundary
// comes closer than r (less a tolerance for chords lying inside flattened arcs).
bool disc_free(const WasteMap& waste, Point c, double r, double eps) {
  return waste.depth(c) < 0 && waste.clearance(c) >= r - eps;
}

// The straight segment between two disc centres keeps a disc of radius r in waste.
bool centres_connected(const WasteMap& waste, Point a, Point b, double r, double eps) {
  const double len = geometry::distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * r))));
  for (int i = 0; i <= n; ++i) {
    const Point q = a + (static_cast<double>(i) / n) * (b - a);
    if (!disc_free(waste, q, r - 0.125 * r, eps)) return false;
  }
  return true;
}

void union_join(std::vector<size_t>& parent, size_t a, size_t b) {
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  parent[find(a)] = find(b);
}

size_t union_find(std::vector<size_t>& parent, size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

LoopSections make_sections(const Curve& curve, const WasteMap& waste, const PlannerConfig& cfg,
                           bool is_hole) {
  LoopSections out;
  const double L = curve.length();
  const double h = auto_step(cfg, L);
  const size_t m = std::max<size_t>(8, static_cast<size_t>(std::ceil(L / h)));
  out.step = L / static_cast<double>(m);

  // Uniform samples plus every corner exactly, so corners are reached, not cut across.
  std::vector<double> at(m);
  for (size_t k = 0; k < m; ++k) at[k] = out.step * static_cast<double>(k);
  std::vector<double> corners = curve.corner_positions();
  std::vector<double> all;
  all.reserve(m + corners.size());
  std::merge(at.begin(), at.end(), corners.begin(), corners.end(), std::back_inserter(all));
  std::vector<Sample>& samples = out.samples;
  const double tiny = 1e-6 * out.step;
  for (size_t k = 0; k < all.size(); ++k) {
    const double s = all[k];
    const bool is_corner = std::binary_search(corners.begin(), corners.end(), s);
    if (!samples.empty() && s - samples.back().s < 0.25 * out.step) {
      // A uniform sample right next to a corner adds nothing but a sliver: keep the corner.
      if (!is_corner || samples.back().corner) continue;
      samples.pop_back();
    }
    Sample smp;
    smp.s = s;
    smp.p = curve.point_at(s);
    smp.corner = is_corner;
    smp.theta_in = curve.heading_at(s - (is_corner ? tiny : 0.0));
    smp.theta_out = curve.heading_at(s + (is_corner ? tiny : 0.0));
    // Window of half a step each side: the turning a path through these samples must make;
    // a corner's own turn stays out of its neighbours' windows (it is the corner's alone).
    if (is_corner) {
      smp.kappa = curve.curvature_at(s, 0.5 * out.step);
    } else {
      double wl = 0.5 * out.step, wr = 0.5 * out.step;
      auto it = std::upper_bound(corners.begin(), corners.end(), s);
      if (it != corners.end()) wr = std::min(wr, 0.999 * (*it - s));
      else if (!corners.empty()) wr = std::min(wr, 0.999 * (corners.front() + L - s));
      if (it != corners.begin()) wl = std::min(wl, 0.999 * (s - *std::prev(it)));
      else if (!corners.empty()) wl = std::min(wl, 0.999 * (s + L - corners.back()));
      smp.kappa = (curve.heading_at(s + wr) - curve.heading_at(s - wl)) / std::max(wl + wr, 1e-12);
    }
    samples.push_back(smp);
  }
  // The last sample may crowd the first (the loop closes).
  if (samples.size() > 1 && L - samples.back().s < 0.25 * out.step && !samples.back().corner)
    samples.pop_back();
  // A path through the samples turns between neighbours by the heading change of each
  // stretch; a sample is as tight as the tighter of its two stretches, so a followed section
  // never turns tighter than its classification promises.
  {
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

  // Closure: a 2*Rmin disc in waste touching the curve at the sample.
  const double r = 2.0 * cfg.rmin;
  // On the closure within 1 % of the disc: every path that relies on the disc is checked
  // against the waste on its own, and polygons drawn for circles need that slack.
  const double eps = 2.0 * cfg.waste_tol + 0.01 * r;
  for (Sample& smp : samples) {
    if (smp.corner && smp.theta_out - smp.theta_in < 0) continue;  // reflex corner: no disc
    const int tries = smp.corner ? 5 : 1;
    static constexpr double kFractions[] = {0.5, 0.0, 1.0, 0.25, 0.75};
    for (int t = 0; t < tries && !smp.on_closure; ++t) {
      const double th = smp.theta_in + kFractions[t] * (smp.theta_out - smp.theta_in);
      const Point c = smp.p + r * right_normal(th);
      if (disc_free(waste, c, r, eps)) {
        smp.on_closure = true;
        smp.disc_centre = c;
      }
    }
  }

  // Reachability (beyond the paper): discs must lie in the waste the cut starts from.
  // Neighbouring on-closure samples share waste; runs separated by inner stretches share it
  // when a disc can slide straight from one to the other.
  const size_t n = samples.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<size_t> run_first, run_last;
  for (size_t k = 0; k < n; ++k) {
    if (!samples[k].on_closure) continue;
    const size_t prev = (k + n - 1) % n;
    if (samples[prev].on_closure) union_join(parent, k, prev);
  }
  for (size_t k = 0; k < n; ++k) {
    const size_t prev = (k + n - 1) % n, next = (k + 1) % n;
    if (samples[k].on_closure && !samples[prev].on_closure) run_first.push_back(k);
    if (samples[k].on_closure && !samples[next].on_closure) run_last.push_back(k);
  }
  if (!run_first.empty()) {
    // run_last[i] is followed (after inner samples) by the next run's first.
    for (size_t i = 0; i < run_last.size(); ++i) {
      const size_t a = run_last[i];
      auto it = std::upper_bound(run_first.begin(), run_first.end(), a);
      const size_t b = it == run_first.end() ? run_first.front() : *it;
      if (union_find(parent, a) == union_find(parent, b)) continue;
      if (centres_connected(waste, samples[a].disc_centre, samples[b].disc_centre, r, eps))
        union_join(parent, a, b);
    }
  }
  // The reachable component: for an outer boundary the one holding the sample farthest from
  // the loop's centroid direction (it sees the unbounded waste); for a hole the largest.
  std::vector<double> weight(n, 0.0);
  size_t extreme = n;
  double best_x = -INFINITY;
  for (size_t k = 0; k < n; ++k) {
    if (!samples[k].on_closure) continue;
    weight[union_find(parent, k)] += 1.0;
    if (samples[k].disc_centre.x > best_x) {
      best_x = samples[k].disc_centre.x;
      extreme = k;
    }
  }
  size_t keep = n;
  if (!is_hole) {
    if (extreme < n) keep = union_find(parent, extreme);
    // A run whose disc slides straight out, along its normal, until it clears the loop's
    // bounding box is in the waste around the loop too, however the inner stretches between
    // it and its neighbours bend: a shallow bay is not a pocket.
    if (extreme < n) {
      geometry::BBox box;
      for (const Sample& sm : samples) box.add(sm.p);
      auto slides_out = [&](const Sample& sm) {
        const Point c = sm.disc_centre, d = (1.0 / r) * (c - sm.p);
        double t = INFINITY;  // along d until the disc is clear of the box
        if (d.x > 1e-9) t = std::min(t, (box.xmax + r - c.x) / d.x);
        if (d.x < -1e-9) t = std::min(t, (box.xmin - r - c.x) / d.x);
        if (d.y > 1e-9) t = std::min(t, (box.ymax + r - c.y) / d.y);
        if (d.y < -1e-9) t = std::min(t, (box.ymin - r - c.y) / d.y);
        return std::isfinite(t) && centres_connected(waste, c, c + std::max(t, 0.0) * d, r, eps);
      };
      for (size_t i = 0; i < run_first.size(); ++i) {
        const size_t a = run_first[i];
        if (union_find(parent, a) == union_find(parent, extreme)) continue;
        // The run's first, middle and last samples.
        size_t len = 1;
        while (samples[(a + len) % n].on_closure && len < n) ++len;
        for (size_t k : {a, (a + len / 2) % n, (a + len - 1) % n})
          if (slides_out(samples[k])) {
            union_join(parent, a, extreme);
            break;
          }
      }
      keep = union_find(parent, extreme);
    }
  } else {
    double best = 0;
    for (size_t k = 0; k < n; ++k)
      if (weight[k] > best) { best = weight[k]; keep = k; }
  }
  for (size_t k = 0; k < n; ++k)
    if (samples[k].on_closure && union_find(parent, k) != keep) samples[k].on_closure = false;

  // Curvature with hysteresis: tight below Rmin, loose above Rmin*(1+band); in between a
  // sample keeps its predecessor's class, so noise near Rmin makes no slivers.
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

  // Short on-closure runs between inner stretches are noise at a tangency: drop them
  // (conservative: inner points are never claimed reorientable).
  auto drop_short_runs = [&](auto is_set, auto clear, double min_len) {
    for (size_t k = 0; k < n; ++k) {
      const size_t p = (k + n - 1) % n;
      if (!is_set(k) || is_set(p)) continue;
      size_t e = k;
      size_t count = 1;
      while (count < n && is_set((e + 1) % n)) { e = (e + 1) % n; ++count; }
      if (count == n) return;
      const double len = std::fmod(samples[e].s - samples[k].s + curve.length(), curve.length());
      if (len < min_len) for (size_t i = 0, q = k; i < count; ++i, q = (q + 1) % n) clear(q);
    }
  };
  drop_short_runs([&](size_t k) { return samples[k].on_closure; },
                  [&](size_t k) { samples[k].on_closure = false; }, cfg.min_section);
  // Short loose stretches between tight ones cannot be followed anyway.
  drop_short_runs([&](size_t k) { return tight[k] == 0; }, [&](size_t k) { tight[k] = 1; },
                  cfg.min_section);

  for (size_t k = 0; k < n; ++k) {
    const bool on = samples[k].on_closure, t = tight[k] == 1;
    samples[k].type = on ? (t ? SectionType::C : SectionType::O) : (t ? SectionType::S : SectionType::I);
  }

  // Runs of equal type, cyclic.
  size_t first_break = n;
  for (size_t k = 0; k < n; ++k)
    if (samples[k].type != samples[(k + n - 1) % n].type) { first_break = k; break; }
  if (first_break == n) {
    out.runs.push_back({0, n - 1, samples[0].type});
    return out;
  }
  for (size_t i = 0; i < n;) {
    const size_t k = (first_break + i) % n;
    size_t len = 1;
    while (len < n && samples[(k + len) % n].type == samples[k].type) ++len;
    out.runs.push_back({k, (k + len - 1) % n, samples[k].type});
    i += len;
  }
  return out;
}

}  // namespace kerf::planner
