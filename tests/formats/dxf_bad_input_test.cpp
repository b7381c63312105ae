// DXF reader, bad input: exactly one InputError naming the file, where (line, entity,
// handle, block path) and why, for the shipped bad files, generated ones, absurd options and
// cut or corrupted samples.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tests/formats/dxf_support.hpp"

// In the support's namespace: its writer, paths and error_of, and the reader's names.
namespace kerf::test::dxf {
namespace {

TEST(DxfBadInput, ShippedFiles) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"open_chain.dxf", {"open chain", "(0, 300) mm", "(0, 0) mm", "LINE handle"}},
      {"truncated.dxf", {"truncated", "without 0/EOF", "ENTITIES"}},
      {"garbage.dxf", {"line 1", "binary data"}},
      {"not_a_dxf.dxf", {"line 1", "group code"}},
      {"empty_drawing.dxf", {"empty", "no entities"}},
      {"nan_coordinate.dxf", {"LINE handle 2B", "line 35", "'nan'", "not a finite number"}},
      {"bad_spline_knots.dxf", {"SPLINE handle", "bad spline data", "knots decrease"}},
      {"spline_knot_count.dxf", {"SPLINE handle 3C", "9 knots", "has 8"}},
      {"zero_radius_circle.dxf", {"CIRCLE handle", "radius 0 is not positive"}},
      {"recursive_block.dxf", {"INSERT handle", "inserts itself", "A -> B -> A"}},
      {"binary.dxf", {"binary DXF is not supported"}},
      {"no_such_file.dxf", {"no such file"}},
  };
  for (const auto& [name, parts] : cases) {
    const std::string path = bad(name);
    const std::string msg = error_of(path);
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << name << ": " << msg;
  }
}

TEST(DxfBadInput, SelfIntersectingAsDrawn) {
  // The region rule unites the loop's lobes; --loops as-drawn refuses it as before.
  ReadOptions as_drawn;
  as_drawn.loops = kerf::geometry::LoopMode::AsDrawn;
  const std::string msg = error_of(bad("self_intersecting.dxf"), as_drawn);
  for (const char* p : {"intersects itself", "LWPOLYLINE handle", "(200, 200)"})
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
  const Drawing d = read_dxf(bad("self_intersecting.dxf"), {});
  EXPECT_FALSE(d.outline.loops.empty());
  EXPECT_TRUE(has_warning(d, "merged")) << ::testing::PrintToString(d.warnings);
}

TEST(DxfBadInput, GeneratedFiles) {
  TempDir dir;
  const std::string head = "0\nSECTION\n2\nENTITIES\n";
  const std::string tail = "0\nENDSEC\n0\nEOF\n";
  const std::string ok = Dxf().square(0, 0, 100).text();
  // A 50-character value quoted in a message: its first 40 characters, then "..." (appended:
  // GCC 12 warns falsely (-Wrestrict) on "'" + std::string).
  std::string quoted_40(1, '\'');
  quoted_40 += std::string(40, 'x');
  quoted_40 += "...'";
  std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {Dxf().arc({0, 0}, -5, 0, 90).text(), {"ARC handle 100", "radius -5 is not positive"}},
      {Dxf().line({0, 0}, {1e12, 0}).line({1e12, 0}, {0, 1}).line({0, 1}, {0, 0}).text(),
       {"LINE handle 100", "absurdly large"}},
      {Dxf().circle({0, 0}, 1e300).text(), {"CIRCLE handle 100", "radius", "absurdly large"}},
      {Dxf().insert("NOPE", {0, 0}).text(), {"INSERT handle 100", "block 'NOPE' is not defined"}},
      {Dxf().begin_block("B").square(0, 0, 10, "0").end_block().insert("B", {0, 0}, 0, 1).text(),
       {"INSERT handle", "scale factor is zero"}},
      {Dxf().begin_block("S").insert("S", {1, 0}, 1, 1, 0, "0").end_block().insert("S", {0, 0}).text(),
       {"inserts itself", "S -> S"}},
      {Dxf().entity("ELLIPSE").xy(10, {0, 0}).xy(11, {100, 0}).g(40, 0.0).text(),
       {"ELLIPSE handle 100", "axis ratio 0"}},
      {head + "0\nLWPOLYLINE\n5\nAB\n90\n3\n10\n0\n20\n0\n10\n1\n20\n0\n" + tail,
       {"LWPOLYLINE handle AB", "declares 3 vertices", "has 2"}},
      {head + "0\nLWPOLYLINE\n5\nAC\n90\n2\n42\n1\n10\n0\n20\n0\n10\n1\n20\n0\n" + tail,
       {"LWPOLYLINE handle AC", "bulge (group 42) before the first vertex"}},
      {head + "0\nLWPOLYLINE\n5\nAD\n10\n0\n20\n0\n" + tail,
       {"LWPOLYLINE handle AD", "before their count (group 90)"}},
      {head + "0\nSPLINE\n5\nAE\n71\n3\n72\n0\n73\n4\n10\n0\n20\n0\n10\n1\n20\n1\n10\n2\n20\n0\n10\n3\n20\n1\n" + tail,
       {"SPLINE handle AE", "bad spline data", "knot count"}},
      {head + "0\nSPLINE\n5\nAF\n71\n3\n72\n0\n73\n0\n74\n1\n11\n0\n21\n0\n" + tail,
       {"SPLINE handle AF", "needs two distinct points"}},
      {head + "0\nLINE\n5\nB0\n10\nabc\n20\n0\n11\n1\n21\n0\n" + tail,
       {"LINE handle B0", "'abc'", "not a decimal number"}},
      {head + "0\nLINE\n5\nB1\n10\n1e999\n20\n0\n11\n1\n21\n0\n" + tail, {"LINE handle B1", "1e999"}},
      {head + "0\nLINE\n5\nB2\nxyz\n0\n" + tail, {"line 9", "expected a group code", "'xyz'"}},
      {head + "0\nLINE\n5\nB3\n9\n$X\n" + tail, {"line 9", "group code 9"}},
      {head + "0\nLINE\n5\nB4\n10\n0\n20\n0\n11\n1\n21\n0\n0\nEOF\n", {"truncated", "missing ENDSEC"}},
      {ok + "0\nLINE\n", {"data after 0/EOF"}},
      {"0\nLINE\n" + ok, {"line 1", "not a DXF file"}},
      {"0\nSECTION\n2\nENTITIES\n0\nSECTION\n2\nBLOCKS\n0\nENDSEC\n0\nEOF\n", {"line 5", "missing ENDSEC"}},
      {"0\nSECTION\n2\nHEADER\n0\nENDSEC\n0\nSECTION\n2\nTABLES\n0\nENDSEC\n0\nEOF\n", {"no ENTITIES section"}},
      {ok.substr(0, ok.size() / 2), {"truncated"}},
      {head + "0\nTEXT\n5\nB5\n10\n0\n20\n0\n1\nhi\n" + tail, {"nothing to cut", "1 TEXT"}},
      {"", {"the file is empty"}},
      {"0\nSECTION\n2\nENTITIES\n0\nLINE\n5\nB6\n10\n" + std::string(2000, '1') + "\n" + tail,
       {"line 10", "longer than"}},
      // The degree limit (formats/dxf/splines.cpp) and the quoted value's length (values.cpp).
      {head + "0\nSPLINE\n5\nAG\n71\n26\n72\n0\n73\n2\n10\n0\n20\n0\n10\n1\n20\n1\n" + tail,
       {"SPLINE handle AG", "bad spline data: degree 26"}},
      {head + "0\nLINE\n5\nB7\n10\n" + std::string(50, 'x') + "\n20\n0\n" + tail,
       {"LINE handle B7", quoted_40, "not a decimal number"}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string path = dir.write(file_name("bad", i), cases[i].first);
    const std::string msg = error_of(path);
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    for (const std::string& p : cases[i].second)
      EXPECT_NE(msg.find(p), std::string::npos) << "case " << i << ": " << msg;
  }
}

TEST(DxfBadInput, AbsurdFlatteningAndBadOptions) {
  TempDir dir;
  const std::string path = dir.write("big.dxf", Dxf().circle({0, 0}, 1e6).text());
  ReadOptions fine;
  fine.tol.chord = 1e-12;  // billions of chords: refused before flattening
  std::string msg = error_of(path, fine);
  EXPECT_NE(msg.find("CIRCLE handle 100"), std::string::npos) << msg;
  EXPECT_NE(msg.find("flattens to more than"), std::string::npos) << msg;

  ReadOptions zero;
  zero.tol.chord = 0;
  msg = error_of(path, zero);
  EXPECT_NE(msg.find("tolerances must be positive"), std::string::npos) << msg;
}

// Cut and corrupted samples never crash or throw anything but InputError.
TEST(DxfBadInput, TruncatedAndCorruptedSamplesFailCleanly) {
  TempDir dir;
  std::mt19937 rng(12345);
  for (const char* name : {"sheet_inches.dxf", "plate_holes.dxf", "cardioid.dxf"}) {
    std::ifstream in(sample(name), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (int k = 0; k < 60; ++k) {
      std::string variant;
      if (k % 2 == 0) {
        variant = text.substr(0, std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng));
      } else {
        variant = text;
        for (int m = 0; m < 3; ++m) {
          const size_t at = std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng);
          variant[at] = "0123456789-.eE\n x9"[std::uniform_int_distribution<int>(0, 17)(rng)];
        }
      }
      const std::string path = dir.write("f.dxf", variant);
      try {
        read_dxf(path, only({"CUT"}));
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u);
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << " variant " << k << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace kerf::test::dxf
