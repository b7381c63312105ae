// The log reader (formats/run_log.hpp): both kinds told apart by their headers, truncated logs read to their last
// whole line with a warning, logs of other programs and damaged rows refused with the file,
// line and reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "formats/run_log.hpp"
#include "tests/diff/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
namespace td = kerf::test::diff;
using kerf::formats::LogKind;
using kerf::formats::read_log;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::vector<td::SynthRow> rows(int n) {
  std::vector<td::SynthRow> out;
  for (int i = 0; i < n; ++i) {
    td::SynthRow r;
    r.t = 0.05 * i;
    r.pose = {1.0 * i, 2.0, 0.5};
    r.ul_ff = 10.0;
    r.ur_ff = 11.0;
    r.ul = 12.0 + i;
    r.ur = 13.0;
    r.solve_ms = 2.5;
    out.push_back(r);
  }
  return out;
}

// The reason of the InputError read_log throws, or "" when it reads.
std::string error_of(const fs::path& p) {
  try {
    read_log(p.string());
  } catch (const kerf::formats::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DiffLogReader, ReadsARunLogWithItsComments) {
  const td::TempDir d("run");
  auto rs = rows(5);
  rs[4].status = "bump";
  td::write_run_log((d / "run.csv").string(), rs, {"# stopped bump: bumper pressed (right)"});
  const auto log = read_log((d / "run.csv").string());
  EXPECT_EQ(log.kind, LogKind::Run);
  ASSERT_EQ(log.rows.size(), 5u);
  EXPECT_DOUBLE_EQ(log.rows[3].t, 0.15);
  EXPECT_DOUBLE_EQ(log.rows[3].x, 3.0);
  EXPECT_DOUBLE_EQ(log.rows[3].ul_ff, 10.0);
  EXPECT_DOUBLE_EQ(log.rows[3].ul_cmd, 15.0);
  EXPECT_DOUBLE_EQ(log.rows[3].solve_ms, 2.5);
  EXPECT_EQ(log.rows[4].status, kerf::formats::RunStatus::Bump);
  EXPECT_TRUE(std::isnan(log.rows[0].ul_actual));
  ASSERT_EQ(log.stops.size(), 1u);
  EXPECT_EQ(log.stops[0].reason, "bump");
  EXPECT_EQ(log.stops[0].message, "bumper pressed (right)");
  EXPECT_EQ(log.program_file.value_or(""), "plan.traj.csv");
  EXPECT_EQ(log.program_sha256.value_or(""), "0000");
  EXPECT_TRUE(log.warnings.empty());
}

TEST(DiffLogReader, ReadsATruthLog) {
  const td::TempDir d("truth");
  td::write_truth_log((d / "t.csv").string(), rows(4));
  const auto log = read_log((d / "t.csv").string());
  EXPECT_EQ(log.kind, LogKind::Truth);
  ASSERT_EQ(log.rows.size(), 4u);
  EXPECT_DOUBLE_EQ(log.rows[2].ul_actual, 14.0);  // the truth log's ul is the actual speed
  EXPECT_DOUBLE_EQ(log.rows[2].ul_cmd, 10.0);
  EXPECT_TRUE(std::isnan(log.rows[2].ul_ff));
  EXPECT_EQ(log.rows[2].mode, kerf::formats::OiMode::Full);
}

TEST(DiffLogReader, ATruncatedLogIsReadToItsLastWholeLine) {
  const td::TempDir d("truncated");
  for (const bool run : {true, false}) {
    const fs::path p = d / (run ? "run.csv" : "truth.csv");
    run ? td::write_run_log(p.string(), rows(50)) : td::write_truth_log(p.string(), rows(50));
    const std::string whole = slurp(p);
    spit(p, whole.substr(0, whole.size() - 9));  // a crash in the middle of the last row
    const auto log = read_log(p.string());
    ASSERT_EQ(log.rows.size(), 49u) << p;
    EXPECT_DOUBLE_EQ(log.rows.back().x, 48.0);
    ASSERT_EQ(log.warnings.size(), 1u);
    const size_t last_line = static_cast<size_t>(std::count(whole.begin(), whole.end(), '\n'));
    EXPECT_NE(log.warnings[0].find(p.string() + ": line " + std::to_string(last_line)), std::string::npos)
        << log.warnings[0];
    EXPECT_NE(log.warnings[0].find("cut off"), std::string::npos);
    // Cut exactly at a line's end: nothing is lost and nothing to say.
    spit(p, whole.substr(0, whole.rfind('\n', whole.size() - 2) + 1));
    const auto clean = read_log(p.string());
    EXPECT_EQ(clean.rows.size(), 49u);
    EXPECT_TRUE(clean.warnings.empty());
  }
}

// A run that crashed mid-row, then resumed into the same log: the cut-off row is skipped with
// a warning, the comment glued onto it is read, and the rows after it are kept.
TEST(DiffLogReader, ACrashThenAResumeInOneLog) {
  const td::TempDir d("resumed");
  const fs::path p = d / "run.csv";
  td::write_run_log(p.string(), rows(10));
  const std::string whole = slurp(p);
  auto more = rows(20);
  more.erase(more.begin(), more.begin() + 10);
  td::write_run_log((d / "more.csv").string(), more, {"# stopped done: the whole program was run"});
  const std::string tail = slurp(d / "more.csv");
  const std::string rows_after = tail.substr(tail.find("\n", tail.find("t,x_ref")) + 1);
  spit(p, whole.substr(0, whole.size() - 9) + "# resumed at progress 0.45 s after 0.45 s\n" + rows_after);
  const auto log = read_log(p.string());
  EXPECT_EQ(log.rows.size(), 19u);  // 9 whole rows before the crash, 10 after
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("line 14: a row cut off"), std::string::npos) << log.warnings[0];
  ASSERT_EQ(log.stops.size(), 1u);
  EXPECT_EQ(log.stops[0].reason, "done");
}

TEST(DiffLogReader, ALogOfAnotherProgramSaysWhatItIs) {
  const td::TempDir d("foreign");
  kerf::formats::Trajectory traj;
  traj.meta = td::synthetic_meta(26.6, 0.05);
  traj.rows.resize(2);
  traj.rows[1].t = 0.05;
  kerf::formats::write_trajectory((d / "plan.traj.csv").string(), traj);
  EXPECT_NE(error_of(d / "plan.traj.csv").find("a kerf trajectory, not a log"), std::string::npos);
  spit(d / "plan.json", "{\"format\": \"kerf-plan\", \"version\": 1}\n");
  EXPECT_NE(error_of(d / "plan.json").find("kerf plan summary"), std::string::npos);
  spit(d / "prog.ngc", "%\nG21\nG1 X1\n%\n");
  EXPECT_NE(error_of(d / "prog.ngc").find("G-code"), std::string::npos);
  spit(d / "empty.csv", "");
  EXPECT_NE(error_of(d / "empty.csv").find("empty file"), std::string::npos);
  spit(d / "other.csv", "# a comment\ntime,lat,lon\n1,2,3\n");
  const std::string other = error_of(d / "other.csv");
  EXPECT_NE(other.find("not a kerf-run log or a kerf-sim truth log"), std::string::npos) << other;
  EXPECT_NE(other.find("line 2"), std::string::npos) << other;
  EXPECT_NE(other.find("time,lat,lon"), std::string::npos) << other;
}

TEST(DiffLogReader, DamagedRunLogsNameTheLineAndTheReason) {
  const td::TempDir d("damaged");
  td::write_run_log((d / "run.csv").string(), rows(5));
  const std::string good = slurp(d / "run.csv");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    spit(d / "bad.csv", s);
    return error_of(d / "bad.csv");
  };
  EXPECT_NE(with("# kerf-run-log 1", "# kerf-run-log 2").find("version 2 is not supported"), std::string::npos);
  EXPECT_NE(with("theta_ref", "heading_ref").find("line 4: a kerf-run log needs the header"), std::string::npos);
  EXPECT_NE(with(",ok,", ",fine,").find("line 5: unknown status 'fine'"), std::string::npos);
  EXPECT_NE(with("0.100000,", "0.1x,").find("line 7: 't' is not a finite number: '0.1x'"), std::string::npos);
  EXPECT_NE(with("0.100000,", "0.01,").find("line 7: t runs backwards"), std::string::npos);
  EXPECT_NE(with(",2.500,ok,0,0,O\n", ",ok\n").find("line 5: 13 fields, the header has 17"), std::string::npos);
  // A run log may say "nan" where no pose has come yet.
  EXPECT_EQ(with("0.000000,0,0,0,0.000000", "0.000000,0,0,0,nan"), "");
}

TEST(DiffLogReader, StatusWordsRoundTrip) {
  for (size_t i = 0; i < kerf::formats::kRunStatusCount; ++i) {
    const auto s = static_cast<kerf::formats::RunStatus>(i);
    EXPECT_EQ(kerf::formats::parse_status(kerf::formats::status_name(s)), s);
  }
  EXPECT_FALSE(kerf::formats::parse_status("OK").has_value());
  EXPECT_FALSE(kerf::formats::is_stop(kerf::formats::RunStatus::Hold));
  EXPECT_TRUE(kerf::formats::is_stop(kerf::formats::RunStatus::Done));
  EXPECT_TRUE(kerf::formats::is_stop(kerf::formats::RunStatus::Watchdog));
}

TEST(DiffLogReader, RunLogKeepsTheReferenceCrossTrackAndProgress) {
  const td::TempDir d("columns");
  const fs::path p = d / "run.csv";
  spit(p,
       "# kerf-run-log 1\n"
       "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind\n"
       "0.1,1.5,2.5,0.25,1,2,0.2,0,0,0,0,-0.75,1,ok,3.5,0,O\n");
  const auto log = read_log(p.string());
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_DOUBLE_EQ(log.rows[0].x_ref, 1.5);
  EXPECT_DOUBLE_EQ(log.rows[0].y_ref, 2.5);
  EXPECT_DOUBLE_EQ(log.rows[0].theta_ref, 0.25);
  EXPECT_DOUBLE_EQ(log.rows[0].cross_track, -0.75);
  EXPECT_DOUBLE_EQ(log.rows[0].progress, 3.5);
  // Without the extra columns there is no progress.
  spit(p, "# kerf-run-log 1\nt,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status\n"
          "0.1,1.5,2.5,0.25,1,2,0.2,0,0,0,0,-0.75,1,ok\n");
  EXPECT_TRUE(std::isnan(read_log(p.string()).rows.at(0).progress));
}

TEST(DiffLogReader, ModeWords) {
  EXPECT_STREQ(kerf::formats::mode_name(kerf::formats::OiMode::Off), "off");
  EXPECT_STREQ(kerf::formats::mode_name(kerf::formats::OiMode::Passive), "passive");
  EXPECT_STREQ(kerf::formats::mode_name(kerf::formats::OiMode::Safe), "safe");
  EXPECT_STREQ(kerf::formats::mode_name(kerf::formats::OiMode::Full), "full");
}

}  // namespace
