// Test support for the DXF reader's tests: a minimal DXF writer (Dxf), a temporary folder,
// sample and bad-file paths, and error_of (the one InputError a read must throw). Shared by
// dxf_reader_test.cpp and dxf_bad_input_test.cpp; nothing here reads geometry.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "formats/readers.hpp"
#include "tests/support/temp_dir.hpp"

namespace kerf::test::dxf {

using kerf::formats::Drawing;
using kerf::formats::InputError;
using kerf::formats::read_dxf;
using kerf::formats::ReadOptions;
using kerf::geometry::Point;
namespace fs = std::filesystem;
using kerf::test::TempDir;

inline std::string sample(const std::string& name) { return std::string(KERF_SOURCE_DIR) + "/samples/" + name; }
inline std::string bad(const std::string& name) {
  return std::string(KERF_SOURCE_DIR) + "/tests/data/dxf/" + name;
}


// Writes minimal but valid ASCII DXF: optional header, blocks, entities.
class Dxf {
 public:
  explicit Dxf(std::optional<int> insunits = 4) : insunits_(insunits) {}

  Dxf& g(int code, const std::string& v) {
    *out_ += std::to_string(code) + "\n" + v + "\n";
    return *this;
  }
  Dxf& g(int code, double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return g(code, s.str());
  }
  Dxf& g(int code, int v) { return g(code, std::to_string(v)); }
  Dxf& entity(const std::string& type, const std::string& layer = "CUT") {
    g(0, type);
    std::ostringstream h;
    h << std::uppercase << std::hex << next_handle_++;
    last_handle_ = h.str();
    g(5, last_handle_);
    return g(8, layer);
  }
  Dxf& xy(int code, Point p) { return g(code, p.x).g(code + 10, p.y); }
  Dxf& line(Point a, Point b, const std::string& layer = "CUT") {
    return entity("LINE", layer).xy(10, a).xy(11, b);
  }
  Dxf& circle(Point c, double r, const std::string& layer = "CUT") {
    return entity("CIRCLE", layer).xy(10, c).g(40, r);
  }
  Dxf& arc(Point c, double r, double a0, double a1, const std::string& layer = "CUT") {
    return entity("ARC", layer).xy(10, c).g(40, r).g(50, a0).g(51, a1);
  }
  // Vertices (x, y, bulge).
  Dxf& lwpolyline(const std::vector<std::tuple<double, double, double>>& v, bool closed,
                  const std::string& layer = "CUT") {
    entity("LWPOLYLINE", layer).g(90, static_cast<int>(v.size())).g(70, closed ? 1 : 0);
    for (const auto& [x, y, b] : v) {
      xy(10, {x, y});
      if (b != 0) g(42, b);
    }
    return *this;
  }
  Dxf& polyline(const std::vector<std::tuple<double, double, double>>& v, bool closed,
                const std::string& layer = "CUT") {
    entity("POLYLINE", layer).g(66, 1).g(70, closed ? 1 : 0).xy(10, {0, 0});
    for (const auto& [x, y, b] : v) {
      entity("VERTEX", layer).xy(10, {x, y});
      if (b != 0) g(42, b);
    }
    return entity("SEQEND", layer);
  }
  Dxf& square(double x0, double y0, double s, const std::string& layer = "CUT") {
    return lwpolyline({{x0, y0, 0}, {x0 + s, y0, 0}, {x0 + s, y0 + s, 0}, {x0, y0 + s, 0}}, true,
                      layer);
  }
  Dxf& begin_block(const std::string& name, Point base = {0, 0}) {
    out_ = &blocks_;
    g(0, "BLOCK").g(8, "0").g(2, name).g(70, 0).xy(10, base).g(3, name);
    return *this;
  }
  Dxf& end_block() {
    g(0, "ENDBLK").g(8, "0");
    out_ = &entities_;
    return *this;
  }
  Dxf& insert(const std::string& name, Point at, double sx = 1, double sy = 1, double rot = 0,
              const std::string& layer = "CUT") {
    return entity("INSERT", layer).g(2, name).xy(10, at).g(41, sx).g(42, sy).g(50, rot);
  }
  const std::string& last_handle() const { return last_handle_; }
  // A LAYER table entry: flags 1 = frozen; a negative colour = off.
  Dxf& layer(const std::string& name, int flags, int colour) {
    layers_ += "0\nLAYER\n2\n" + name + "\n70\n" + std::to_string(flags) + "\n62\n" + std::to_string(colour) +
               "\n6\nCONTINUOUS\n";
    ++layer_count_;
    return *this;
  }

  std::string text() const {
    std::string s;
    if (insunits_) s += "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n" + std::to_string(*insunits_) + "\n0\nENDSEC\n";
    if (!layers_.empty())
      s += "0\nSECTION\n2\nTABLES\n0\nTABLE\n2\nLAYER\n70\n" + std::to_string(layer_count_) + "\n" + layers_ +
           "0\nENDTAB\n0\nENDSEC\n";
    if (!blocks_.empty()) s += "0\nSECTION\n2\nBLOCKS\n" + blocks_ + "0\nENDSEC\n";
    return s + "0\nSECTION\n2\nENTITIES\n" + entities_ + "0\nENDSEC\n0\nEOF\n";
  }

 private:
  std::optional<int> insunits_;
  std::string blocks_, entities_, layers_;
  int layer_count_ = 0;
  std::string* out_ = &entities_;
  int next_handle_ = 0x100;
  std::string last_handle_;
};

// "<stem><n>.dxf" (built with += : GCC 12 warns falsely (-Wrestrict) on "a" + to_string()).
inline std::string file_name(const char* stem, long n) {
  std::string s = stem;
  s += std::to_string(n);
  s += ".dxf";
  return s;
}

inline bool has_warning(const Drawing& d, const std::string& part) {
  return std::any_of(d.warnings.begin(), d.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// The message of the one InputError that reading `path` must throw.
inline std::string error_of(const std::string& path, const ReadOptions& options = {}) {
  try {
    read_dxf(path, options);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not an InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << path << ": read without error";
  return {};
}

inline ReadOptions only(std::vector<std::string> layers) {
  ReadOptions o;
  o.layers = std::move(layers);
  return o;
}

}  // namespace kerf::test::dxf
