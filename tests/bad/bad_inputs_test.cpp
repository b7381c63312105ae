// Runs kerf on every bad input under tests/bad/ and compares its one-line message and exit
// status with the expectation the file carries (README.md in this folder): a file that is
// accepted, crashes, prints something else or writes anything fails its test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/process.hpp"

namespace kerf::test {
namespace {

namespace fs = std::filesystem;

// The issue asks for at least this many bad files; fewer means files went missing.
constexpr size_t kMinimumBadFiles = 60;

const fs::path kBadDir = fs::path(KERF_SOURCE_DIR) / "tests" / "bad";

bool is_case(const fs::path& p) {
  static const char* const kNotCases[] = {".expect", ".md", ".py", ".cpp", ".txt"};
  if (!fs::is_regular_file(p) && !fs::is_directory(p)) return false;
  const std::string name = p.filename().string();
  if (name == "CMakeLists.txt" || name.rfind("mutate", 0) == 0) return false;
  return std::none_of(std::begin(kNotCases), std::end(kNotCases),
                      [&](const char* ext) { return p.extension() == ext; });
}

// Cases are the files of the format folders (tests/bad/dxf/...), and folders named *.case
// (a directory passed where a file belongs).
std::vector<std::string> cases() {
  std::vector<std::string> out;
  for (const auto& dir : fs::directory_iterator(kBadDir)) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (is_case(f.path()) && (f.is_regular_file() || f.path().extension() == ".case"))
        out.push_back(fs::relative(f.path(), KERF_SOURCE_DIR).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string first_line(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

// The expectation: a sidecar FILE.expect, else the file's first-line comment
// ("# ...", "<!-- ... -->", or a DXF 999 group whose text is on line 2).
std::string expectation(const std::string& file) {
  const fs::path p = fs::path(KERF_SOURCE_DIR) / file;
  const fs::path sidecar = p.string() + ".expect";
  if (fs::exists(sidecar)) return first_line(sidecar);
  if (fs::is_directory(p)) return "";
  std::string line = first_line(p);
  if (line.rfind("# ", 0) == 0) return line.substr(2);
  if (line.rfind("<!-- ", 0) == 0 && line.size() >= 9 && line.substr(line.size() - 4) == " -->")
    return line.substr(5, line.size() - 9);
  if (line == "999" || line == "  999") {
    std::ifstream in(p, std::ios::binary);
    std::getline(in, line);
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }
  return "";
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

struct Expected {
  std::string args;     // after "kerf "
  int status = -1;
  std::string message;  // the whole of stderr, one line
};

// "kerf ARGS => STATUS: MESSAGE"
std::optional<Expected> parse(const std::string& text) {
  const size_t arrow = text.find(" => ");
  if (text.rfind("kerf ", 0) != 0 || arrow == std::string::npos) return std::nullopt;
  Expected e;
  e.args = text.substr(5, arrow - 5);
  const size_t colon = text.find(": ", arrow);
  if (colon == std::string::npos) return std::nullopt;
  e.status = std::atoi(text.substr(arrow + 4, colon - arrow - 4).c_str());
  e.message = text.substr(colon + 2);
  return e;
}

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, GivesItsExactMessageAndStatusAndWritesNothing) {
  const std::string file = GetParam();
  const std::string text = expectation(file);
  const auto expected = parse(text);
  ASSERT_TRUE(expected) << file << ": no expectation 'kerf ARGS => STATUS: MESSAGE' (got '" << text << "')";
  const fs::path out = fs::temp_directory_path() / ("kerf-bad-" + std::to_string(::getpid()) + "-" +
                                                    fs::path(file).filename().string());
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string args = replace_all(replace_all(expected->args, "{file}", file), "{out}", out.string());
  // stderr alone: stdout may carry a banner (kerf plan's tool line).
  const ProcessResult r = run_process(std::string("cd ") + KERF_SOURCE_DIR + " && { " + KERF_EXE + " " + args +
                                      " 2>&1 >/dev/null; }");
  EXPECT_EQ(r.status, expected->status) << file << ": kerf " << args << "\n" << r.out;
  EXPECT_EQ(r.out, replace_all(replace_all(expected->message, "{file}", file), "{out}", out.string()) + "\n")
      << file;
  std::vector<std::string> written;
  for (const auto& f : fs::recursive_directory_iterator(out)) written.push_back(f.path().string());
  EXPECT_TRUE(written.empty()) << file << ": wrote " << (written.empty() ? "" : written.front());
  fs::remove_all(out);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = fs::path(info.param).lexically_relative("tests/bad").string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(cases()), test_name);

TEST(BadInputs, ThereAreEnoughOfThem) { EXPECT_GE(cases().size(), kMinimumBadFiles); }

}  // namespace
}  // namespace kerf::test
