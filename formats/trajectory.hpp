// The trajectory file `S.traj.csv`, version 1 (docs/formats.md): value types, a strict reader
// and an atomic writer. The planner writes it, `kerf check` and the executor read it.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/atomic_file.hpp"
#include "formats/input_error.hpp"

namespace kerf::formats {

// One sample. Units mm, s, rad; see docs/formats.md for each column's meaning.
struct TrajectoryRow {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // unwrapped
  double v = 0.0;      // signed: negative = reversing
  double kappa = 0.0;  // signed 1/mm, left turn positive
  int dir = 0;         // +1 cutting forward, -1 reversing, 0 stopped
  int cut = 0;         // index of the continuous blade-in-material run
  int section = -1;    // plan.json section id, -1 for links
  char kind = 'L';     // one of O C I S L
};

// The metadata line. "units" is always "mm,s,rad" and so is not a field.
struct TrajectoryMeta {
  double rmin = 0.0;  // mm
  double feed = 0.0;  // mm/s
  double dt = 0.0;    // s
  double kerf = 0.0;  // mm, blade kerf width
  std::string source;
  std::string kerf_version;
  std::optional<double> accel;       // mm/s^2
  std::optional<double> wheel_base;  // mm
  std::optional<double> wheel_max;   // mm/s
  std::optional<std::string> tool;
  std::optional<std::string> robot;
  std::optional<std::string> source_sha256;
  // Every other key, as the text of one JSON object ("" when there are none). Kept so that
  // tools can add fields without a new version; the writer refuses keys that clash with
  // the typed fields above.
  std::string extra_json;
};

struct Trajectory {
  TrajectoryMeta meta;
  std::vector<TrajectoryRow> rows;
};

// The column header line, exactly.
inline constexpr const char* kTrajectoryHeader = "t,x,y,theta,v,kappa,dir,cut,section,kind";

// Strict reader. Throws InputError(path, "line N", reason) for anything that is not a
// version-1 trajectory: first line, metadata (required keys and their types), header, and
// every field of every row (finite numbers, integers, dir in {-1,0,1}, kind in OCISL).
// It does not judge the motion (time order, speeds, geometry): that is `kerf check`'s job,
// so that such faults are reported with their time and place rather than as a bad file.
Trajectory read_trajectory(const std::string& path);


// Writes the whole file to a temporary name in the target's folder, syncs it, and renames
// it over `path`, so readers see the old file or the new one, never half of one.
// Precision: t 6 decimals (1 us), x, y, v 6 decimals, theta 9, kappa 10.
// Throws std::invalid_argument for values that cannot be written (non-finite numbers,
// bad dir or kind, bad extra_json; nothing is touched), WriteError for I/O failures.
void write_trajectory(const std::string& path, const Trajectory& trajectory);

// The same into a file being made (atomic_file.hpp), left for its owner to commit: a plan's
// files are made side by side and put in place together. Throws as above; on a throw the
// file holds part of the trajectory, and its owner drops it.
void write_trajectory(PendingFile& file, const Trajectory& trajectory);

}  // namespace kerf::formats
