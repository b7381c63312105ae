// Internal to kerf_check: collects violations into a CheckReport, merging consecutive rows
// of one kind into one run that keeps its worst sample; at most `max_per_kind` runs are kept
// per kind while the counts stay exact. Use: add() per sample in violation, add_whole() for
// a violation that is its own run, finish() once at the end (flushes and sorts).
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>

#include "check/check.hpp"

namespace kerf::check::detail {

class Recorder {
 public:
  Recorder(CheckReport& report, size_t max_per_kind) : rep_(report), max_(max_per_kind) {}

  template <class Message>
  void add(ViolationKind k, long row, double t, geometry::Point p, double amount, double limit, Message&& message) {
    const size_t ki = static_cast<size_t>(k);
    ++rep_.counts[ki];
    std::optional<Violation>& run = open_[ki];
    if (run && row >= 0 && row <= run->last_row + 1) {
      run->first_row = std::min(run->first_row, row);
      run->last_row = std::max(run->last_row, row);
      ++run->samples;
      if (amount > run->amount) set_worst(*run, row, t, p, amount, limit, message());
      return;
    }
    flush(ki);
    Violation v;
    v.kind = k;
    v.first_row = v.last_row = row;
    set_worst(v, row, t, p, amount, limit, message());
    run = std::move(v);
  }
  // The worst amount of the open run of kind k if a violation at `row` would join it.
  double open_amount(ViolationKind k, long row) const {
    const std::optional<Violation>& run = open_[static_cast<size_t>(k)];
    return run && row >= 0 && row <= run->last_row + 1 ? run->amount : -std::numeric_limits<double>::infinity();
  }
  // A violation that is its own run (coverage stretches).
  void add_whole(Violation v, size_t samples) {
    const size_t ki = static_cast<size_t>(v.kind);
    rep_.counts[ki] += samples;
    if (stored_[ki] < max_) {
      ++stored_[ki];
      rep_.violations.push_back(std::move(v));
    }
  }
  void finish() {
    for (size_t k = 0; k < kViolationKindCount; ++k) flush(k);
    std::stable_sort(rep_.violations.begin(), rep_.violations.end(), [](const Violation& a, const Violation& b) {
      return a.kind != b.kind ? a.kind < b.kind : a.first_row < b.first_row;
    });
  }

 private:
  static void set_worst(Violation& v, long row, double t, geometry::Point p, double amount, double limit, std::string msg) {
    v.row = row;
    v.t = t;
    v.x = p.x;
    v.y = p.y;
    v.amount = amount;
    v.limit = limit;
    v.message = std::move(msg);
  }
  void flush(size_t k) {
    if (!open_[k]) return;
    if (stored_[k] < max_) {
      ++stored_[k];
      rep_.violations.push_back(std::move(*open_[k]));
    }
    open_[k].reset();
  }

  CheckReport& rep_;
  size_t max_;
  std::array<std::optional<Violation>, kViolationKindCount> open_;
  std::array<size_t, kViolationKindCount> stored_{};
};

}  // namespace kerf::check::detail
