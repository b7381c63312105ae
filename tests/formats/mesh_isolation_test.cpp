// assimp cannot take kerf down: meshes that crash, abort or hang assimp (mutants of the
// samples, kept in tests/bad/mesh/) become InputErrors, and PLY headers that lie about their
// counts are refused before assimp sees them.
#include <gtest/gtest.h>

#include <chrono>

#include "formats/mesh_import.hpp"
#include "formats/mesh_precheck.hpp"
#include "formats/readers.hpp"

namespace kerf::formats {
namespace {

std::string bad(const std::string& name) { return std::string(KERF_SOURCE_DIR) + "/tests/bad/mesh/" + name; }

std::string reason_of(const std::string& path) {
  try {
    read_mesh(path, ReadOptions{});
  } catch (const InputError& e) {
    return e.reason();
  }
  return "accepted";
}

TEST(MeshIsolation, AnAssimpSegfaultIsOneError) {
  EXPECT_EQ(reason_of(bad("ply_assimp_segfault_mangled_numbers.ply")).rfind("assimp crashed reading it (", 0), 0u);
}

TEST(MeshIsolation, AnAssimpAssertInA3mfIsOneError) {
  EXPECT_EQ(reason_of(bad("3mf_ai_assert_zip.3mf")),
            "assimp aborted reading it (ai_assert failure in ./code/AssetLib/3MF/D3MFOpcPackage.cpp(170): "
            "mRootStream != nullptr): the file is damaged or not a mesh assimp reads");
}

TEST(MeshIsolation, ATruncatedPlyHeaderIsRefusedBeforeAssimpLoopsOnIt) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(reason_of(bad("ply_mutant_hang_truncated_header.ply")),
            "the header has no end_header line (the file is truncated)");
  // Refused by the header check, not by the child's CPU limit (10 s).
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(MeshIsolation, TheChildsSoupIsTheSameAsAnInProcessRead) {
  const std::string path = std::string(KERF_SOURCE_DIR) + "/samples/bracket.stl";
  const mesh::Soup here = mesh::import_soup(path, 1.0);
  const mesh::Soup there = mesh::import_soup_isolated(path, 1.0, ChildLimits{});
  ASSERT_EQ(here.vertices.size(), there.vertices.size());
  ASSERT_EQ(here.triangles.size(), there.triangles.size());
  EXPECT_EQ(here.mesh_names, there.mesh_names);
  EXPECT_EQ(here.zmin, there.zmin);
  EXPECT_EQ(here.zmax, there.zmax);
  for (size_t i = 0; i < here.vertices.size(); ++i) EXPECT_EQ(here.vertices[i].x, there.vertices[i].x);
  for (size_t i = 0; i < here.triangles.size(); ++i) EXPECT_EQ(here.triangles[i].v, there.triangles[i].v);
}

TEST(MeshIsolation, AnErrorInTheChildKeepsItsWhereAndReason) {
  EXPECT_THROW(
      {
        try {
          mesh::import_soup_isolated(std::string(KERF_SOURCE_DIR) + "/tests/data/mesh/nan.obj", 1.0, ChildLimits{});
        } catch (const InputError& e) {
          EXPECT_FALSE(e.where().empty());
          EXPECT_NE(e.reason().find("not a finite number"), std::string::npos) << e.reason();
          throw;
        }
      },
      InputError);
}

TEST(MeshIsolation, AShortMessageFromTheChildIsAnErrorNotACrash) {
  const std::string whole = mesh::encode(mesh::import_soup(std::string(KERF_SOURCE_DIR) + "/samples/wedge.stl", 1.0));
  for (size_t cut : {size_t{0}, size_t{1}, size_t{9}, whole.size() / 2, whole.size() - 1})
    EXPECT_THROW(mesh::decode("x", whole.substr(0, cut)), InputError) << cut;
  EXPECT_NO_THROW(mesh::decode("x", whole));
}

std::string ply_reason(const std::string& bytes) {
  try {
    check_mesh_bytes("m.ply", bytes, "ply");
  } catch (const InputError& e) {
    return e.where() + ": " + e.reason();
  }
  return "passed";
}

const std::string kHead =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kBody = "0 0 0\n1 0 0\n0 1 1\n3 0 1 2\n";

TEST(PlyCheck, PassesAPlausibleFileAndNonPly) {
  EXPECT_EQ(ply_reason(kHead + kBody), "passed");
  EXPECT_EQ(ply_reason("solid x\n"), "passed");
}

TEST(PlyCheck, RefusesCountsTheDataCannotHold) {
  std::string h = kHead;
  h.replace(h.find("vertex 3"), 8, "vertex 3000");
  EXPECT_EQ(ply_reason(h + kBody),
            "PLY header line 3: element 'vertex' declares 3000 rows, but the 26 bytes after the header hold at most 4");
}

// assimp reads a PLY after one line end ("\nply", "\r\nply"), so the check does too; it
// looped for kerf's whole CPU limit on such a header without end_header (found by fuzz_mesh).
TEST(PlyCheck, ChecksAHeaderAfterOneLineEndAsAssimpReadsIt) {
  for (const std::string lead : {"\n", "\r\n"}) {
    EXPECT_EQ(ply_reason(lead + kHead + kBody), "passed");
    std::string h = kHead;
    h.replace(h.find("vertex 3"), 8, "vertex 3000");
    EXPECT_EQ(ply_reason(lead + h + kBody),
              "PLY header line 4: element 'vertex' declares 3000 rows, but the 26 bytes after the header hold at most 4");
    EXPECT_EQ(ply_reason(lead + kHead.substr(0, 40)),
              "PLY header: the header has no end_header line (the file is truncated)");
  }
  EXPECT_EQ(ply_reason("\n\n" + kHead.substr(0, 40)), "passed");  // assimp refuses the magic itself
  EXPECT_NO_THROW(check_mesh_bytes("m.obj", "\n" + kHead.substr(0, 40), "obj"));  // not a .ply
}

TEST(PlyCheck, RefusesBinaryCountsTheDataCannotHold) {
  std::string h = kHead;
  h.replace(h.find("ascii"), 5, "binary_little_endian");
  EXPECT_EQ(ply_reason(h + std::string(36, '\0')),
            "PLY header line 7: element 'face' declares 1 rows, but the 0 bytes after the header hold at most 0");
}

TEST(PlyCheck, RefusesUnknownTypesFormatsAndCounts) {
  std::string h = kHead;
  EXPECT_EQ(ply_reason(std::string(h).replace(h.find("float y"), 5, "quad") + kBody),
            "PLY header line 5: unknown property type 'quad'");
  EXPECT_EQ(ply_reason(std::string(h).replace(h.find("ascii"), 5, "utf8") + kBody),
            "PLY header line 2: unknown format 'utf8'");
  EXPECT_EQ(ply_reason(std::string(h).replace(h.find("face 1"), 6, "face -1") + kBody),
            "PLY header line 7: element 'face' has count '-1', not a whole number");
  EXPECT_EQ(ply_reason(h.substr(0, 40)), "PLY header: the header has no end_header line (the file is truncated)");
}

}  // namespace
}  // namespace kerf::formats
