// The trajectory file, version 1: round trip, every malformed case names its line, and the
// writer never leaves a half-written or clobbered file.
#include "formats/trajectory.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>


using namespace kerf::formats;
namespace fs = std::filesystem;

namespace {

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("kerf-traj-test-" + std::to_string(::getpid()) + "-" + std::to_string(++n_));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(path_), fs::directory_iterator())); }

 private:
  fs::path path_;
  static inline int n_ = 0;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

Trajectory sample() {
  Trajectory tr;
  tr.meta.rmin = 127.0;
  tr.meta.feed = 26.6;
  tr.meta.dt = 0.05;
  tr.meta.kerf = 1.5;
  tr.meta.source = "cardioid.svg";
  tr.meta.kerf_version = "0.1.0";
  tr.meta.accel = 50.0;
  tr.meta.wheel_base = 235.0;
  tr.meta.wheel_max = 500.0;
  tr.meta.tool = "paper-create";
  tr.meta.robot = "create1";
  tr.meta.source_sha256 = "ab12";
  tr.meta.extra_json = R"({"note":"hi \"there\"","pilot":[1,2]})";
  const char kinds[] = "OCISL";
  for (int i = 0; i < 200; ++i) {
    TrajectoryRow r;
    r.t = 0.05 * i + 1e-7 * i;
    r.x = 1000.0 * std::sin(0.1 * i) + 1.0 / 3.0;
    r.y = -250.0 * std::cos(0.07 * i) - 2.0 / 7.0;
    r.theta = 0.01 * i * i - 12.345678901234;
    r.v = (i % 3 == 0 ? -1.0 : 1.0) * 26.6 * (i % 5) / 5.0;
    r.kappa = (i % 7 - 3) / 381.0;
    r.dir = r.v > 0 ? 1 : r.v < 0 ? -1 : 0;
    r.cut = i / 50;
    r.section = i % 4 == 0 ? -1 : i / 10;
    r.kind = r.section == -1 ? 'L' : kinds[i % 4];
    tr.rows.push_back(r);
  }
  return tr;
}

const std::string kGoodHead =
    "# kerf-trajectory 1\n"
    "# {\"units\":\"mm,s,rad\",\"rmin\":127.0,\"feed\":26.6,\"dt\":0.05,\"source\":\"c.svg\",\"kerf\":0,"
    "\"kerf_version\":\"0.1.0\"}\n"
    "t,x,y,theta,v,kappa,dir,cut,section,kind\n";
const std::string kGoodRow = "0.000000,12.500000,0.000000,1.570796,0.000000,0.000000,0,0,0,O\n";

// Reads `text` as a trajectory, expects an InputError at `line` whose reason mentions `words`.
void expect_error(const std::string& text, int line, const std::string& words) {
  TempDir d;
  const std::string f = d.file("bad.traj.csv");
  spit(f, text);
  try {
    read_trajectory(f);
    ADD_FAILURE() << "expected an InputError for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f);
    EXPECT_EQ(e.where(), "line " + std::to_string(line)) << e.what();
    EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TrajectoryFormat, RoundTrip) {
  TempDir d;
  const Trajectory tr = sample();
  const std::string f = d.file("s.traj.csv");
  write_trajectory(f, tr);
  const Trajectory back = read_trajectory(f);
  EXPECT_EQ(back.meta.rmin, tr.meta.rmin);
  EXPECT_EQ(back.meta.feed, tr.meta.feed);
  EXPECT_EQ(back.meta.dt, tr.meta.dt);
  EXPECT_EQ(back.meta.kerf, tr.meta.kerf);
  EXPECT_EQ(back.meta.source, tr.meta.source);
  EXPECT_EQ(back.meta.kerf_version, tr.meta.kerf_version);
  EXPECT_EQ(back.meta.accel, tr.meta.accel);
  EXPECT_EQ(back.meta.wheel_base, tr.meta.wheel_base);
  EXPECT_EQ(back.meta.wheel_max, tr.meta.wheel_max);
  EXPECT_EQ(back.meta.tool, tr.meta.tool);
  EXPECT_EQ(back.meta.robot, tr.meta.robot);
  EXPECT_EQ(back.meta.source_sha256, tr.meta.source_sha256);
  EXPECT_EQ(back.meta.extra_json, tr.meta.extra_json);
  ASSERT_EQ(back.rows.size(), tr.rows.size());
  for (size_t i = 0; i < tr.rows.size(); ++i) {
    const TrajectoryRow &a = tr.rows[i], &b = back.rows[i];
    // Half a unit in the last written decimal (ties may round either way).
    EXPECT_NEAR(b.t, a.t, 5.001e-7);
    EXPECT_NEAR(b.x, a.x, 5.001e-7);
    EXPECT_NEAR(b.y, a.y, 5.001e-7);
    EXPECT_NEAR(b.theta, a.theta, 5.001e-10);
    EXPECT_NEAR(b.v, a.v, 5.001e-7);
    EXPECT_NEAR(b.kappa, a.kappa, 5.001e-11);
    EXPECT_EQ(b.dir, a.dir);
    EXPECT_EQ(b.cut, a.cut);
    EXPECT_EQ(b.section, a.section);
    EXPECT_EQ(b.kind, a.kind);
  }
  // Writing what was read gives the same bytes.
  const std::string f2 = d.file("again.traj.csv");
  write_trajectory(f2, back);
  EXPECT_EQ(slurp(f), slurp(f2));
}

// A trajectory of several write pieces (a few MB) comes back row for row, with the rows at
// the pieces' seams intact.
TEST(TrajectoryFormat, ALargeTrajectoryIsWrittenWholeInPieces) {
  TempDir d;
  Trajectory tr = sample();
  const TrajectoryRow first = tr.rows.front();
  tr.rows.clear();
  for (int i = 0; i < 60000; ++i) {
    TrajectoryRow r = first;
    r.t = 0.05 * i;
    r.x = 1000.0 + 0.123456 * i;
    r.section = i % 7;
    tr.rows.push_back(r);
  }
  const std::string f = d.file("large.traj.csv");
  write_trajectory(f, tr);
  EXPECT_GT(slurp(f).size(), size_t{3} << 20);
  const Trajectory back = read_trajectory(f);
  ASSERT_EQ(back.rows.size(), tr.rows.size());
  for (size_t i = 0; i < tr.rows.size(); ++i) {
    EXPECT_NEAR(back.rows[i].t, tr.rows[i].t, 5.001e-7) << i;
    EXPECT_NEAR(back.rows[i].x, tr.rows[i].x, 5.001e-7) << i;
    EXPECT_EQ(back.rows[i].section, tr.rows[i].section) << i;
  }
}

// What kerf writes, kerf reads: a plan that cuts nothing has no rows, and one with a single
// row (a lone pilot hole) has one; both come back as written.
TEST(TrajectoryFormat, NoRowsAndOneRowRoundTrip) {
  TempDir d;
  for (size_t keep : {size_t{0}, size_t{1}}) {
    Trajectory tr = sample();
    tr.rows.resize(keep);
    const std::string f = d.file("r" + std::to_string(keep) + ".traj.csv");
    write_trajectory(f, tr);
    const Trajectory back = read_trajectory(f);
    EXPECT_EQ(back.rows.size(), keep);
    const std::string f2 = d.file("again" + std::to_string(keep) + ".traj.csv");
    write_trajectory(f2, back);
    EXPECT_EQ(slurp(f), slurp(f2));
  }
}

TEST(TrajectoryFormat, WrittenFileMatchesTheDocumentedLayout) {
  TempDir d;
  Trajectory tr;
  tr.meta.rmin = 127.0;
  tr.meta.feed = 26.6;
  tr.meta.dt = 0.05;
  tr.meta.source = "cardioid.svg";
  tr.meta.kerf_version = "0.1.0";
  TrajectoryRow r;
  r.x = 12.5;
  r.theta = 1.5707963267948966;
  r.kappa = -0.0;
  r.section = 0;
  r.kind = 'O';
  tr.rows.push_back(r);
  const std::string f = d.file("c.traj.csv");
  write_trajectory(f, tr);
  EXPECT_EQ(slurp(f),
            "# kerf-trajectory 1\n"
            "# {\"units\":\"mm,s,rad\",\"rmin\":127.0,\"feed\":26.6,\"dt\":0.05,\"kerf\":0.0,\"source\":\"cardioid.svg\","
            "\"kerf_version\":\"0.1.0\"}\n"
            "t,x,y,theta,v,kappa,dir,cut,section,kind\n"
            "0.000000,12.500000,0.000000,1.570796327,0.000000,0.0000000000,0,0,0,O\n");
}

TEST(TrajectoryFormat, ReadsTheDocumentedExampleWithCommentsAndCrlf) {
  TempDir d;
  const std::string f = d.file("ok.traj.csv");
  std::string text = kGoodHead;
  text.insert(text.find("t,x"), "# a further comment\n");
  text += kGoodRow;
  for (size_t p = 0; (p = text.find('\n', p)) != std::string::npos; p += 2) text.replace(p, 1, "\r\n");
  spit(f, text);
  const Trajectory tr = read_trajectory(f);
  ASSERT_EQ(tr.rows.size(), 1u);
  EXPECT_EQ(tr.rows[0].x, 12.5);
  EXPECT_EQ(tr.rows[0].kind, 'O');
  EXPECT_EQ(tr.meta.rmin, 127.0);
  EXPECT_FALSE(tr.meta.accel.has_value());
  EXPECT_TRUE(tr.meta.extra_json.empty());
}

TEST(TrajectoryFormat, MalformedFilesNameTheLine) {
  const std::string head = kGoodHead, row = kGoodRow;
  auto meta = [](const std::string& json) {
    return "# kerf-trajectory 1\n# " + json + "\nt,x,y,theta,v,kappa,dir,cut,section,kind\n" + kGoodRow;
  };
  const std::string ok_meta =
      R"("units":"mm,s,rad","feed":26.6,"dt":0.05,"source":"c.svg","kerf":0,"kerf_version":"0.1.0")";
  expect_error("", 1, "empty");
  expect_error("# kerf-trajectory\n", 1, "not a kerf trajectory");
  expect_error("t,x,y\n", 1, "not a kerf trajectory");
  expect_error("# kerf-trajectory 2\n" + head.substr(head.find('\n') + 1) + row, 1, "unsupported trajectory version '2'");
  expect_error("# kerf-trajectory 1\n", 2, "missing the metadata");
  expect_error("# kerf-trajectory 1\n{\"rmin\":1}\n", 2, "expected '# '");
  expect_error(meta("{\"rmin\":127.0,"), 2, "not valid JSON");
  expect_error(meta("[1,2]"), 2, "must be a JSON object");
  expect_error(meta("{" + ok_meta + "}"), 2, "'rmin' is missing");
  expect_error(meta("{\"rmin\":-1," + ok_meta + "}"), 2, "'rmin' must be positive");
  expect_error(meta("{\"rmin\":\"127\"," + ok_meta + "}"), 2, "'rmin' must be a number");
  expect_error(meta(R"({"rmin":127,"units":"in,s,rad","feed":26.6,"dt":0.05,"source":"c.svg","kerf":0,"kerf_version":"0"})"),
               2, "'units'");
  expect_error(meta(R"({"rmin":127,"units":"mm,s,rad","feed":26.6,"dt":0.05,"source":"c.svg","kerf":-1,"kerf_version":"0"})"),
               2, "'kerf' must be zero or more");
  expect_error(meta(R"({"rmin":127,"units":"mm,s,rad","feed":26.6,"dt":0.05,"source":3,"kerf":0,"kerf_version":"0"})"), 2,
               "'source' must be a string");
  expect_error(meta("{\"rmin\":127,\"accel\":0," + ok_meta + "}"), 2, "'accel' must be positive");
  const std::string pre = head.substr(0, head.find("t,x"));
  expect_error(pre, 3, "missing the column header");
  expect_error(pre + "# c\nt,y,x,theta,v,kappa,dir,cut,section,kind\n" + row, 4, "expected the column header");
  expect_error(pre + "t,x,y,theta,v,kappa,dir,cut,section,kind,extra\n" + row, 3, "expected the column header");
  expect_error(head + row + "0.05,1,2,3,4,5,0,0,0\n", 5, "9 fields, expected 10");
  expect_error(head + row + "0.05,1,2,3,4,5,0,0,0,O,1\n", 5, "more than 10 fields");
  expect_error(head + row + row + "0.05,1.2.3,2,3,4,5,0,0,0,O\n", 6, "column 'x': '1.2.3' is not a number");
  expect_error(head + "0.05,1,,3,4,5,0,0,0,O\n", 4, "column 'y'");
  expect_error(head + "0.05,1, 2,3,4,5,0,0,0,O\n", 4, "column 'y'");
  expect_error(head + "0.05,1,2,nan,4,5,0,0,0,O\n", 4, "column 'theta': 'nan' is not a finite number");
  expect_error(head + "0.05,1,2,3,inf,5,0,0,0,O\n", 4, "column 'v'");
  expect_error(head + "0.05,1,2,3,4,5,2,0,0,O\n", 4, "column 'dir': '2' must be -1, 0 or 1");
  expect_error(head + "0.05,1,2,3,4,5,1.0,0,0,O\n", 4, "column 'dir': '1.0' is not an integer");
  expect_error(head + "0.05,1,2,3,4,5,1,-1,0,O\n", 4, "column 'cut'");
  expect_error(head + "0.05,1,2,3,4,5,1,0,-2,O\n", 4, "column 'section'");
  expect_error(head + "0.05,1,2,3,4,5,1,0,0,X\n", 4, "column 'kind': 'X' must be one of O C I S L");
  expect_error(head + "0.05,1,2,3,4,5,1,0,0,OO\n", 4, "column 'kind'");
  expect_error(head + "0.05,1,2,3,4,5,1,0,0,\n", 4, "column 'kind'");
  expect_error(head + row + "\n" + row, 5, "empty line");
  expect_error(head + row + "# late comment\n", 5, "expected 10");
}

TEST(TrajectoryFormat, MissingFileIsAnInputError) {
  EXPECT_THROW(read_trajectory("/nonexistent/kerf/x.traj.csv"), InputError);
  TempDir d;
  EXPECT_THROW(read_trajectory(d.path().string()), InputError);
}

TEST(TrajectoryFormat, WriteReplacesAnOldFile) {
  TempDir d;
  const std::string f = d.file("s.traj.csv");
  spit(f, "old");
  write_trajectory(f, sample());
  EXPECT_EQ(read_trajectory(f).rows.size(), 200u);
  EXPECT_EQ(d.entries(), 1u);  // no temporary left behind
}

TEST(TrajectoryFormat, BadValuesLeaveTheOldFileUntouched) {
  TempDir d;
  const std::string f = d.file("s.traj.csv");
  spit(f, "old");
  Trajectory tr = sample();
  tr.rows[150].x = std::nan("");
  EXPECT_THROW(write_trajectory(f, tr), std::invalid_argument);
  tr = sample();
  tr.rows[3].kind = 'Q';
  EXPECT_THROW(write_trajectory(f, tr), std::invalid_argument);
  tr = sample();
  tr.meta.rmin = 0;
  EXPECT_THROW(write_trajectory(f, tr), std::invalid_argument);
  tr = sample();
  tr.meta.extra_json = R"({"rmin":3})";
  EXPECT_THROW(write_trajectory(f, tr), std::invalid_argument);
  tr.meta.extra_json = "{oops";
  EXPECT_THROW(write_trajectory(f, tr), std::invalid_argument);
  EXPECT_EQ(slurp(f), "old");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(TrajectoryFormat, WriteIntoAMissingFolderFails) {
  TempDir d;
  const std::string f = d.file("no/such/folder/s.traj.csv");
  EXPECT_THROW(write_trajectory(f, sample()), WriteError);
  EXPECT_EQ(d.entries(), 0u);
}

TEST(TrajectoryFormat, FailedRenameLeavesTheTargetAndNoTemporary) {
  // The target is a non-empty directory: the data is written, the rename fails.
  TempDir d;
  const std::string f = d.file("s.traj.csv");
  fs::create_directories(f);
  spit(f + "/keep", "keep");
  EXPECT_THROW(write_trajectory(f, sample()), WriteError);
  EXPECT_EQ(slurp(f + "/keep"), "keep");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(TrajectoryFormat, WriteIntoAReadOnlyFolderLeavesTheOldFile) {
  // /proc refuses new files even to root.
  EXPECT_THROW(write_trajectory("/proc/kerf-test.traj.csv", sample()), WriteError);
  if (::geteuid() == 0) GTEST_SKIP() << "root may write into read-only folders";
  TempDir d;
  const std::string f = d.file("s.traj.csv");
  spit(f, "old");
  fs::permissions(d.path(), fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(write_trajectory(f, sample()), WriteError);
  fs::permissions(d.path(), fs::perms::owner_all);
  EXPECT_EQ(slurp(f), "old");
  EXPECT_EQ(d.entries(), 1u);
}
