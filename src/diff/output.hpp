// `kerf diff`'s two printed forms of a DiffResult: text for people (units on every figure)
// and JSON for scripts (schema in docs/formats.md, overall figures first). Neither writes
// files nor decides the exit status.
#pragma once

#include <optional>
#include <string>

#include "diff/figures.hpp"

namespace kerf::diff {

// What was compared, for the headings.
struct DiffSource {
  std::string plan_file;
  std::string log_file;
  LogKind log_kind = LogKind::Run;
  size_t plan_rows = 0;
  double plan_length_mm = 0.0;
  double plan_duration_s = 0.0;
  std::optional<std::string> program_sha256;  // the run log's, when it names one
};

DiffSource source_of(const PlanPath& plan, const std::string& plan_file, const Log& log);

// The peak cross-track limit of --max-error, when given.
struct ErrorLimit {
  double limit_mm = 0.0;
  bool exceeded = false;
};

std::string diff_text(const DiffSource& source, const DiffResult& result, const std::optional<ErrorLimit>& limit);
std::string diff_json(const DiffSource& source, const DiffResult& result, const std::optional<ErrorLimit>& limit);

const char* log_kind_name(LogKind kind);  // "run" or "truth"

}  // namespace kerf::diff
