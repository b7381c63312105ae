// libFuzzer target: a mesh read the way kerf reads one (import_soup_isolated): kerf's header
// check here, then assimp and kerf's soup collection in a child process under limits, the
// soup or error sent back in kerf's wire format and decoded here. An input "stl\n<bytes>"
// uses that format hint (the seed corpus is made so); otherwise the first byte picks one of
// every format assimp lists (kerf hands every extension but .dxf and .svg to assimp).
//
// assimp's crashes, aborts and hangs end the child, as they do in kerf, so this runs in one
// process without libFuzzer's fork mode. One child reads many inputs (reader_child.hpp: a
// process per input costs ten times the reading); its coverage is merged back
// (child_coverage.hpp). A child that dies in kerf's code, or throws anything but InputError,
// is a crash here (child_report.hpp); one that dies in assimp's is counted, and the counts
// are printed at exit ("fuzz_mesh: ...", which scripts/fuzz reports).
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "formats/input_error.hpp"
#include "formats/isolated_call.hpp"
#include "formats/mesh_import.hpp"
#include "formats/mesh_precheck.hpp"
#include "tests/fuzz/child_coverage.hpp"
#include "tests/fuzz/child_report.hpp"
#include "tests/fuzz/reader_child.hpp"

namespace {

namespace mesh = kerf::formats::mesh;
using kerf::formats::ChildStatus;
using kerf::fuzz::Owner;

std::vector<std::string> hints() {
  aiString list;
  Assimp::Importer().GetExtensionList(list);  // "*.3ds;*.obj;..."
  std::vector<std::string> out;
  std::stringstream s(list.C_Str());
  for (std::string item; std::getline(s, item, ';');)
    if (item.rfind("*.", 0) == 0) out.push_back(item.substr(2));
  return out;
}

// The format hint and the file's bytes of a fuzz input.
std::pair<std::string, std::string> split(const std::string& input) {
  static const std::vector<std::string> kHints = hints();
  constexpr size_t kLongestHint = 8;
  const size_t newline = input.find('\n');
  if (newline != std::string::npos && newline <= kLongestHint &&
      std::find(kHints.begin(), kHints.end(), input.substr(0, newline)) != kHints.end())
    return {input.substr(0, newline), input.substr(newline + 1)};
  return {kHints[static_cast<unsigned char>(input[0]) % kHints.size()], input.substr(1)};
}

// Tighter than kerf's (10 s of CPU, 30 s of wall time): an input, with the child's stack
// printed after the wall limit (half as long again), must end inside libFuzzer's 10 s
// timeout (scripts/fuzz), even on a loaded machine. A quarter second of CPU (a timer,
// reader_child.cpp) reads every input of the campaigns' corpus that ends at all: of its 1320
// inputs, the same 36 (assimp's endless loops) reach the limit at 1 s and at 0.25 s, with the
// same coverage, and 42 at 0.1 s; replaying the corpus took 58 s of CPU at 1 s and 31 s at
// 0.25 s. An endless loop in kerf's soup code is still caught at it with its stack. With 3 s
// (RLIMIT_CPU, whole seconds, so 3 to 4 s), the inputs that reach the limit took 70 s of every
// 100 s of a campaign, and it ran 10 inputs/s; at 1 s, 26/s from the same corpus
// (docs/fuzzing.md).
kerf::formats::ChildLimits child_limits(double cpu_seconds = 0.25) {
  kerf::formats::ChildLimits limits;
  limits.cpu_seconds = cpu_seconds;
  limits.wall_seconds = std::max(5.0, 1.5 * cpu_seconds);
  return limits;
}

// The CPU timer stops the child wherever it is, so a child stopped at the limit in kerf's code
// may have spent nearly all of it in assimp: such an input is read again in a child with this
// much CPU, and only a second stop in kerf's code is kerf's (an endless loop there reaches any
// limit). Set by crash-afd15fab (fuzz_mesh on 29c0741): an OBJ that assimp took 0.19 s to
// refuse, stopped while kerf built the error message; alone it reads in 0.19 s. Within
// libFuzzer's 10 s timeout with the first child's 0.25 s and the wall limit.
constexpr double kRetryCpuSeconds = 2.0;

// A stop in kerf's code at the retry's limit too is read a last time with this much CPU, in a
// child of its own; only a third stop in kerf's code is kerf's. Set by crash-30e03831
// (fuzz_mesh on 11e742f): a 212-byte NFF of 33 spheres, which assimp makes into some 10^5
// triangles; kerf welds them in 0.09 s in Release but past 2 s in this sanitized build on the
// loaded machine, and the campaign stopped on it. kerf's own reading is linear in the
// triangles; assimp's spheres are what a small file can multiply. With the first two limits,
// 8.25 s of CPU at most: under the 10 s that scripts/fuzz calls a hang. A child that stops
// waiting on the sanitizer runtime's own lock (crash-2047fb1a, below) reaches it too.
constexpr double kLastCpuSeconds = 6.0;

// In the child: one input, its coverage first.
std::string read_in_child(const std::string& input) {
  kerf::fuzz::reset_counters();
  const auto [hint, bytes] = split(input);
  std::string result;
  try {
    result = mesh::encode(mesh::import_soup_from_memory(bytes, hint, 1.0));
  } catch (const kerf::formats::InputError& e) {
    result = mesh::encode_error(e.where(), e.reason());
  }
  return kerf::fuzz::counters_snapshot() + result;
}

// How the children that did not finish an input ended, printed at exit.
struct Tally {
  size_t inputs = 0, crashed = 0, aborted = 0, cpu = 0, memory = 0, wall = 0, report = 0, no_stack = 0;
  size_t read_again = 0;  // stopped at the CPU limit in kerf's code, read again (kRetryCpuSeconds)
  size_t read_last = 0;   // stopped there again, read a third time (kLastCpuSeconds)
  size_t stuck_in_runtime = 0;  // of these, stuck on a sanitizer runtime lock the second time
  size_t unshared_at = 0;       // the input after which the children stopped sharing a symbolizer

  void count(ChildStatus status, Owner owner) {
    if (owner == Owner::Unknown && status != ChildStatus::OutOfMemory) ++no_stack;
    switch (status) {
      case ChildStatus::Crashed: ++crashed; break;
      case ChildStatus::Aborted: ++aborted; break;
      case ChildStatus::CpuLimit: ++cpu; break;
      case ChildStatus::OutOfMemory: ++memory; break;
      case ChildStatus::TimedOut: ++wall; break;
      default: ++report;  // the sanitizers end a child with status 1 after their report
    }
  }
};

Tally tally;

std::string sharing_line() {
  if (tally.unshared_at == 0) return "one symbolizer shared by the children throughout";
  return "each child started its own symbolizer after input " + std::to_string(tally.unshared_at) +
         " (the shared one was gone or out of step)";
}

void print_tally() {
  std::fprintf(stderr,
               "fuzz_mesh: %zu inputs; the reading child died in assimp on %zu: %zu crashed, %zu aborted, "
               "%zu at the CPU limit, %zu at the memory limit, %zu at the wall limit, %zu by a sanitizer "
               "report (%zu of these left no stack); %zu read again after a stop at the CPU limit in kerf's code, "
               "%zu of them a third time (%zu stuck on a sanitizer runtime lock the second time); %s\n",
               tally.inputs, tally.crashed + tally.aborted + tally.cpu + tally.memory + tally.wall + tally.report,
               tally.crashed, tally.aborted, tally.cpu, tally.memory, tally.wall, tally.report, tally.no_stack,
               tally.read_again, tally.read_last, tally.stuck_in_runtime, sharing_line().c_str());
}

[[noreturn]] void kerf_failed(const std::string& what, const std::string& report) {
  std::fprintf(stderr, "%s\nfuzz_mesh: the reading child %s\n", report.c_str(), what.c_str());
  __builtin_trap();
}

kerf::fuzz::ChildReports& reports() {
  static kerf::fuzz::ChildReports kReports;
  return kReports;
}

// One reading of `input` in `reader`'s child; `report` is what a child that did not finish
// left (empty when it did).
kerf::formats::ChildResult read_once(kerf::fuzz::ReaderChild& reader, const std::string& input,
                                     kerf::fuzz::ChildReport& report) {
  static const bool kShared = (reports().share_symbolizer(), true);
  (void)kShared;
  kerf::formats::ChildResult r = reader.run(input);
  if (r.status == ChildStatus::Done) {
    report = {};
    return r;
  }
  reports().resync_symbolizer();
  if (tally.unshared_at == 0 && !reports().sharing_symbolizer()) tally.unshared_at = tally.inputs;
  report = reports().take();
  return r;
}

// The parent's side of import_soup_isolated.
void read_isolated(const std::string& input) {
  static kerf::fuzz::ReaderChild child(read_in_child, [] { reports().prepare_child(); }, child_limits());
  static kerf::fuzz::ReaderChild again(read_in_child, [] { reports().prepare_child(); },
                                       child_limits(kRetryCpuSeconds));
  static kerf::fuzz::ReaderChild last(read_in_child, [] { reports().prepare_child(); },
                                      child_limits(kLastCpuSeconds));
  const auto [hint, bytes] = split(input);
  const std::string name = "<memory>." + hint;
  kerf::formats::check_mesh_bytes(name, bytes, hint);
  kerf::fuzz::ChildReport report;
  kerf::formats::ChildResult r = read_once(child, input, report);
  if (r.status == ChildStatus::CpuLimit && report.owner == Owner::Kerf) {
    ++tally.read_again;
    r = read_once(again, input, report);
  }
  // A child stuck on the sanitizer runtime's own lock was not running kerf's code, whatever
  // the frames beneath: crash-2047fb1a (fuzz_mesh on 97b20c1), whose retry spent its 2 s
  // spinning in StackDepotBase::lock under an allocation of encode_error; alone, and in a
  // replay of the whole corpus, it reads in 25 ms (docs/fuzzing.md). It and any other second
  // stop in kerf's code are read a last time (kLastCpuSeconds).
  if (r.status == ChildStatus::CpuLimit && report.owner == Owner::Kerf) {
    ++tally.read_last;
    if (report.in_runtime_lock) ++tally.stuck_in_runtime;
    r = read_once(last, input, report);
  }
  if (r.status == ChildStatus::Done) {
    mesh::decode(name, kerf::fuzz::take_counters(r.output));
    return;
  }
  if (report.owner == Owner::Kerf) kerf_failed("died in kerf's code", report.text);
  if (r.status == ChildStatus::Failed && report.owner == Owner::Unknown)
    kerf_failed("failed: " + r.detail, report.text);  // an exception other than InputError
  tally.count(r.status, report.owner);
}

// One small mesh read in this process first: assimp's symbols are bound and its static state
// made here once, not again in every child.
bool warm_up() {
  mesh::import_soup_from_memory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj", 1.0);
  return std::atexit(print_tally) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool kReady = warm_up();
  if (size == 0 || !kReady) return 0;
  ++tally.inputs;
  try {
    read_isolated(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
