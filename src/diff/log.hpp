// The logs kerf diff reads, under kerf diff's names. The types, the status words and the
// reader are formats/run_log.hpp's (shared with kerf-run, which writes the run log, and kerf
// view); this header only brings them into kerf::diff. It adds nothing of its own.
#pragma once

#include "formats/run_log.hpp"

namespace kerf::diff {

using formats::describe_foreign;
using formats::is_stop;
using formats::kNoValue;
using formats::kRunLogHeader;
using formats::kRunLogMagic;
using formats::kRunStatusCount;
using formats::kTruthLogHeader;
using formats::Log;
using formats::LogKind;
using formats::LogRow;
using formats::mode_name;
using formats::OiMode;
using formats::parse_status;
using formats::read_log;
using formats::RunStatus;
using formats::status_name;
using formats::StopNote;

}  // namespace kerf::diff
