// The readers' limits (docs/formats.md, Limits): past each, one clear error before the memory
// is spent. Big inputs are sparse files or a count just past the limit, never gigabytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "formats/readers.hpp"
#include "formats/size_limit.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kerf-limits-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A sparse file of `bytes` that starts with `head`: no disk space, a real size.
  std::string sparse(const std::string& name, const std::string& head, std::uintmax_t bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << head;
    fs::resize_file(path, bytes);
    return path;
  }

  std::string message(const std::string& path) {
    try {
      read_drawing(path, ReadOptions{});
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  }

  fs::path dir_;
};

constexpr std::uintmax_t kTwoGigabytes = std::uintmax_t{2} << 30;

TEST_F(Limits, ATwoGigabyteDxfIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.dxf", "  0\nSECTION\n", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is larger than 1 GiB");
}

TEST_F(Limits, ATwoGigabyteSvgIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\">", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is 2.0 GiB, over the 256 MiB limit for SVG drawings");
}

TEST_F(Limits, ATwoGigabyteMeshIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.stl", "solid big\n", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is 2.0 GiB, over the 1.0 GiB limit for meshes");
}

TEST_F(Limits, ADxfPastTwoMillionEntitiesIsRefusedWhileScanning) {
  // 2·10^6 + 1 POINT entities in 20 MB: the count, not the size, is what is refused.
  const std::string path = (dir_ / "many.dxf").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << "  0\nSECTION\n  2\nENTITIES\n";
    for (int i = 0; i < 2'000'001; ++i) out << "  0\nPOINT\n";
    out << "  0\nENDSEC\n  0\nEOF\n";
  }
  const std::string m = message(path);
  EXPECT_NE(m.find("more than 2000000 entities and table records (kerf's limit)"), std::string::npos) << m;
}

TEST_F(Limits, SizeLimitPassesFilesUnderIt) {
  const std::string p = sparse("small.svg", "<svg/>", 1000);
  EXPECT_NO_THROW(refuse_larger_than(p, kMaxSvgBytes, "SVG drawings"));
  EXPECT_NO_THROW(refuse_larger_than((dir_ / "missing.svg").string(), kMaxSvgBytes, "SVG drawings"));
}

}  // namespace
}  // namespace kerf::formats
