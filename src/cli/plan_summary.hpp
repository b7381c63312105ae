// The lines `kerf plan` prints for one planned drawing: status, sections by type, lengths,
// time, the files written, the first unreachable stretches, pilot holes and warnings.
// It only formats: the figures come from the pipeline's Result.
#pragma once

#include <string>

#include "pipeline/pipeline.hpp"

namespace kerf::cli {

// `input` as given, `stem` the output path without extension.
std::string plan_summary(const std::string& input, const std::string& stem, const pipeline::Result& result,
                         const pipeline::Settings& settings, const pipeline::Outputs& outputs);

}  // namespace kerf::cli
