// `kerf check TRAJ --against DRAWING`: the independent verifier (src/check, docs/check.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "check/check.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "cli/read_options.hpp"
#include "formats/readers.hpp"
#include "formats/trajectory.hpp"

namespace kerf::cli {
namespace {

struct CheckArgs {
  std::string trajectory;
  std::string against;
  std::optional<std::string> plan;
  std::optional<double> rmin;
  std::optional<double> kerf;
  bool json = false;
  size_t show = 3;
  std::string max_memory;  // "" = the default (cli/memory_option.hpp)
  ReaderArgs reader;
};

// S.plan.json next to S.traj.csv (or S.csv).
std::string default_plan_path(const std::string& traj) {
  const std::string suffixes[] = {".traj.csv", ".csv"};
  for (const std::string& s : suffixes)
    if (traj.size() > s.size() && traj.compare(traj.size() - s.size(), s.size(), s) == 0)
      return traj.substr(0, traj.size() - s.size()) + ".plan.json";
  return traj + ".plan.json";
}

using Json = nlohmann::ordered_json;  // keys in the order written, summary first

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json optional_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

std::string where(const check::Violation& v) {
  char buf[160];
  if (std::isnan(v.t))
    std::snprintf(buf, sizeof buf, " at (%.1f, %.1f)", v.x, v.y);
  else
    std::snprintf(buf, sizeof buf, " at t=%.2f s (%.1f, %.1f)", v.t, v.x, v.y);
  std::string s = buf;
  if (v.first_row >= 0 && v.last_row > v.first_row)
    s += ", rows " + std::to_string(v.first_row) + "-" + std::to_string(v.last_row);
  else if (v.row >= 0)
    s += ", row " + std::to_string(v.row);
  return s;
}

void print_text(const CheckArgs& a, const check::CheckReport& r, const std::string& plan_note) {
  std::printf("kerf check: %s against %s\n", a.trajectory.c_str(), a.against.c_str());
  std::printf("  %zu rows, %.2f s; forward %.1f mm, reverse %.1f mm, lifted %.1f mm\n", r.rows, r.duration,
              r.length_forward, r.length_reverse, r.length_lifted);
  auto opt = [](const std::optional<double>& v, const char* unit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g %s", v ? *v : 0.0, unit);
    return v ? std::string(buf) : std::string("not set");
  };
  std::printf("  Rmin %g mm, kerf %g mm, feed %g mm/s, accel %s, wheel base %s, wheel max %s\n", r.rmin, r.kerf,
              r.feed, opt(r.accel, "mm/s^2").c_str(), opt(r.wheel_base, "mm").c_str(),
              opt(r.wheel_max, "mm/s").c_str());
  std::printf("  unreachable: %s\n", plan_note.c_str());
  const check::Coverage& c = r.coverage;
  std::printf("  coverage: %.2f %% of the reachable target curve within %.2f mm of the path (%.1f of %.1f mm",
              100.0 * c.fraction, check::Tolerances{}.coverage_distance, c.covered_length, c.target_length);
  if (c.excluded_length > 0) std::printf("; %.1f mm excluded as unreachable", c.excluded_length);
  std::printf(")\n");
  if (c.uncovered_stretches > 0)
    std::printf("  longest uncovered stretch %.2f mm at (%.1f, %.1f), %zu stretch%s in all\n", c.longest_uncovered,
                c.longest_at.x, c.longest_at.y, c.uncovered_stretches, c.uncovered_stretches == 1 ? "" : "es");
  size_t failed = 0;
  for (size_t ci = 0; ci < check::kCheckCount; ++ci) {
    const auto chk = static_cast<check::Check>(ci);
    const size_t n = r.count(chk);
    failed += n > 0;
    std::printf("  (%zu) %-10s %s", ci + 1, check::name(chk), n ? "FAIL" : "PASS");
    if (n) {
      std::printf("  %zu sample%s in violation:", n, n == 1 ? "" : "s");
      for (size_t k = 0; k < check::kViolationKindCount; ++k) {
        const auto kind = static_cast<check::ViolationKind>(k);
        if (check::check_of(kind) == chk && r.counts[k]) std::printf(" %s %zu", check::name(kind), r.counts[k]);
      }
    }
    std::printf("  (%zu checked)\n", r.checked[ci]);
  }
  for (size_t k = 0; k < check::kViolationKindCount; ++k) {
    const auto kind = static_cast<check::ViolationKind>(k);
    size_t shown = 0, total = 0;
    for (const check::Violation& v : r.violations) {
      if (v.kind != kind) continue;
      ++total;
      if (shown++ < a.show) std::printf("    %s: %s%s\n", check::name(kind), v.message.c_str(), where(v).c_str());
    }
    if (total > a.show) std::printf("    %s: ... and %zu more\n", check::name(kind), total - a.show);
  }
  std::printf("result: %s", r.ok() ? "PASS" : "FAIL");
  if (!r.ok()) std::printf(" (%zu of %zu checks)", failed, check::kCheckCount);
  std::printf("\n");
}

Json report_json(const CheckArgs& a, const check::CheckReport& r, const std::optional<std::string>& plan) {
  Json checks = Json::array();
  for (size_t ci = 0; ci < check::kCheckCount; ++ci) {
    const auto chk = static_cast<check::Check>(ci);
    checks.push_back({{"id", ci + 1}, {"name", check::name(chk)}, {"pass", r.passed(chk)},
                      {"violations", r.count(chk)}, {"checked", r.checked[ci]}});
  }
  Json counts = Json::object();
  for (size_t k = 0; k < check::kViolationKindCount; ++k)
    counts[check::name(static_cast<check::ViolationKind>(k))] = r.counts[k];
  Json violations = Json::array();
  for (const check::Violation& v : r.violations)
    violations.push_back({{"kind", check::name(v.kind)}, {"check", check::name(check::check_of(v.kind))},
                          {"row", v.row}, {"first_row", v.first_row}, {"last_row", v.last_row},
                          {"samples", v.samples}, {"t", number_or_null(v.t)}, {"x", v.x}, {"y", v.y},
                          {"amount", number_or_null(v.amount)}, {"limit", v.limit}, {"message", v.message}});
  const check::Coverage& c = r.coverage;
  return {{"trajectory", a.trajectory},
          {"drawing", a.against},
          {"plan", plan ? Json(*plan) : Json(nullptr)},
          {"unreachable_excluded", r.unreachable_polylines},
          {"ok", r.ok()},
          {"parameters",
           {{"rmin", r.rmin}, {"kerf", r.kerf}, {"feed", r.feed}, {"accel", optional_json(r.accel)},
            {"wheel_base", optional_json(r.wheel_base)}, {"wheel_max", optional_json(r.wheel_max)}}},
          {"rows", r.rows},
          {"duration", r.duration},
          {"lengths", {{"forward", r.length_forward}, {"reverse", r.length_reverse}, {"lifted", r.length_lifted}}},
          {"coverage",
           {{"fraction", c.fraction}, {"fraction_of_all", c.fraction_of_all}, {"target_length", c.target_length},
            {"covered_length", c.covered_length}, {"excluded_length", c.excluded_length},
            {"longest_uncovered", c.longest_uncovered}, {"longest_at", {c.longest_at.x, c.longest_at.y}},
            {"uncovered_stretches", c.uncovered_stretches}, {"samples", c.samples}}},
          {"checks", checks},
          {"counts", counts},
          {"violations", violations}};
}

ExitStatus run_check(const CheckArgs& a) {
  auto fail = [&](const std::string& message) {
    std::cerr << "kerf check: " << message << "\n";
    if (a.json) std::cout << Json{{"ok", false}, {"error", message}}.dump(2) << "\n";
    return ExitStatus::Failed;
  };
  if (!apply_memory_option(a.max_memory, "check")) return ExitStatus::Failed;
  const std::string* reading = &a.trajectory;  // the file an allocation failure names
  try {
    const formats::Trajectory tr = formats::read_trajectory(a.trajectory);
    reading = &a.against;
    const formats::Drawing drawing = formats::read_drawing(a.against, to_read_options(a.reader));
    reading = &a.trajectory;  // the plan file's stretches are few; the check works on the trajectory
    std::optional<std::string> plan = a.plan;
    std::string plan_note;
    if (!plan) {
      const std::string guess = default_plan_path(a.trajectory);
      std::error_code ec;
      if (std::filesystem::is_regular_file(guess, ec))
        plan = guess;
      else
        plan_note = "nothing excluded (no plan file " + guess + ")";
    }
    std::vector<geometry::Polyline> unreachable;
    if (plan) {
      unreachable = check::unreachable_from_plan(*plan);
      double len = 0.0;
      for (const auto& pl : unreachable)
        for (size_t i = 0; i + 1 < pl.size(); ++i) len += geometry::distance(pl[i], pl[i + 1]);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f mm", len);
      plan_note = unreachable.empty() ? "none reported by " + *plan
                                      : std::to_string(unreachable.size()) + " stretch" +
                                            (unreachable.size() == 1 ? "" : "es") + " (" + buf + ") from " + *plan +
                                            " excluded from coverage";
    }
    check::CheckOptions opt;
    opt.rmin = a.rmin;
    opt.kerf = a.kerf;
    const check::CheckReport r = check::check_trajectory(tr, drawing.outline, unreachable, opt);
    if (a.json)
      std::cout << report_json(a, r, plan).dump(2) << "\n";
    else
      print_text(a, r, plan_note);
    return r.ok() ? ExitStatus::Ok : ExitStatus::Failed;
  } catch (const formats::InputError& e) {
    return fail(e.what());
  } catch (const geometry::GeometryError& e) {
    return fail(a.against + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  } catch (const std::bad_alloc&) {
    return fail(out_of_memory(*reading));
  }
}

}  // namespace

void add_check_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] =
      make_command<CheckArgs>(app, "check", "Verify a trajectory against its drawing (exit 0 all checks hold, 1 not)");
  cmd->add_option("trajectory", args->trajectory, "The trajectory, S.traj.csv")->required();
  cmd->add_option("--against", args->against, "The drawing it was planned from (.dxf, .svg, mesh)")->required();
  cmd->add_option("--plan", args->plan,
                  "Plan summary whose unreachable stretches are excluded from coverage "
                  "(default: S.plan.json next to S.traj.csv, if there is one)");
  cmd->add_option("--rmin", args->rmin, "Minimum turning radius, mm (default: from the trajectory)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--kerf", args->kerf, "Kerf width, mm (default: from the trajectory)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--show", args->show, "Violations shown per kind in the text output")->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (see docs/check.md) instead of text");
  finish_command(*cmd, args, status, run_check);
}

}  // namespace kerf::cli
