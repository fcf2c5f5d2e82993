// Mesh files whose header or indices assimp would trust (PLY, OFF, OBJ) are checked before the
// import: a bad header ends in an InputError naming the file, never in assimp looping or allocating
// for it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/error.h"
#include "scene_test_util.h"
#include "scenes/mesh.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The message LoadMeshAsset gives for a file `name` holding `text`, with the files `beside` (name,
// text) next to it, or "" if it loads.
std::string MeshHeaderError(const std::string& name, const std::string& text,
                            const std::map<std::string, std::string>& beside = {}) {
  // A folder of the test's own: ctest runs tests side by side.
  const test_util::TempDir dir;
  for (const auto& [other, other_text] : beside) dir.Write(other, other_text);
  const fs::path path = dir.Write(name, text);
  try {
    LoadMeshAsset(MeshRef{.path = path});
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

const char kTetraPly[] =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(MeshHeader, LoadsAWellFormedPly) { EXPECT_EQ(MeshHeaderError("tetra.ply", kTetraPly), ""); }

// Found by fuzz/mesh_fuzzer: assimp's PLY reader never returned.
TEST(MeshHeader, RefusesAPlyElementWithoutACount) {
  std::string text = kTetraPly;
  text.replace(text.find("element vertex 4"), 16, "element vertex\xff\xff");
  const std::string error = MeshHeaderError("no_count.ply", text);
  EXPECT_THAT(error, HasSubstr("no_count.ply"));
  EXPECT_THAT(error, HasSubstr("a PLY element line `element NAME COUNT` (line 3)"));
}

TEST(MeshHeader, RefusesAPlyCountLargerThanTheFile) {
  std::string text = kTetraPly;
  text.replace(text.find("element face 4"), 14, "element face 4000000000");
  EXPECT_THAT(MeshHeaderError("huge.ply", text),
              HasSubstr("header declares 4000000000 elements but the file has only"));
}

TEST(MeshHeader, RefusesAPlyHeaderWithoutEndHeader) {
  std::string text = kTetraPly;
  text.resize(text.find("end_header"));
  EXPECT_THAT(MeshHeaderError("unended.ply", text),
              HasSubstr("a PLY header ending in `end_header` within 1000 lines"));
}

// Real files carry lines PLY does not define (Blender: "Created by ..."); assimp skips them.
TEST(MeshHeader, LeavesUnknownPlyHeaderLinesToAssimp) {
  std::string text = kTetraPly;
  text.insert(text.find("element vertex"), "Created by hand\n");
  EXPECT_EQ(MeshHeaderError("created_by.ply", text), "");
}

const char kTriangleObj[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf -3 -2 -1\n";

TEST(MeshHeader, LoadsAnObjWithPositiveAndNegativeIndices) {
  EXPECT_EQ(MeshHeaderError("triangle.obj", kTriangleObj), "");
}

// Found by fuzz/mesh_fuzzer: assimp's OBJ reader crashed (SEGV) on a face index past the
// vertices.
TEST(MeshHeader, RefusesAnObjIndexPastTheElementsDefinedSoFar) {
  std::string text = kTriangleObj;
  text.replace(text.find("f 1/1 2/1 3/1"), 13, "f 1/1 2/1 33/");
  EXPECT_THAT(MeshHeaderError("past.obj", text),
              HasSubstr("past.obj: OBJ indices that refer to elements defined before them; line "
                        "5 has `33` with 3 vertices so far"));
  text = kTriangleObj;
  text.replace(text.find("f 1/1"), 5, "f 1/2");
  EXPECT_THAT(MeshHeaderError("uv.obj", text), HasSubstr("has `2` with 1 texture coordinates"));
}

// Assimp ends a line at \r, \0 and \f too: a face behind a NUL in a comment is still checked.
TEST(MeshHeader, ChecksAnObjStatementBehindANul) {
  std::string text = kTriangleObj;
  text.replace(text.find("f 1/1"), 5, std::string("# c\0f 1/2", 10));
  EXPECT_THAT(MeshHeaderError("nul.obj", text),
              HasSubstr("line 5 has `2` with 1 texture coordinates so far"));
}

// The message LoadMeshAsset gives for mesh.obj holding `obj` next to `mtl_name` holding `mtl`.
std::string ObjWithMtlError(const std::string& obj, const std::string& mtl_name,
                            const std::string& mtl) {
  return MeshHeaderError("mesh.obj", obj, {{mtl_name, mtl}});
}

const char kObjWithMaterial[] = "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";

TEST(MeshHeader, LoadsAnObjWhoseMtlStartsWithComments) {
  EXPECT_EQ(ObjWithMtlError(kObjWithMaterial, "mesh.mtl", "# by hand\n\nnewmtl a\n  Kd 1 0 0\n"),
            "");
}

// Found by fuzz/mesh_fuzzer: assimp's MTL reader crashed (SEGV) on a texture statement before
// the first material.
TEST(MeshHeader, RefusesAnMtlStatementBeforeTheFirstNewmtl) {
  const std::string error =
      ObjWithMtlError(kObjWithMaterial, "mesh.mtl", "# c\nmap_Kd x.png\nnewmtl a\n");
  EXPECT_THAT(error, HasSubstr("mesh.mtl:2: `map_Kd x.png`: MTL statements only after a `newmtl "
                               "NAME` line that starts its line"));
  // Assimp does not skip the blanks before a first-line `newmtl`: it crashed on this too.
  EXPECT_THAT(ObjWithMtlError(kObjWithMaterial, "mesh.mtl", " newmtl a\nmap_Kd x.png\n"),
              HasSubstr("mesh.mtl:1: ` newmtl a`"));
}

// Assimp falls back to the OBJ's own name with .mtl when the named library is missing.
TEST(MeshHeader, ChecksTheMtlAssimpFallsBackTo) {
  std::string obj = kObjWithMaterial;
  obj.replace(obj.find("mesh.mtl"), 8, "gone.mtl");
  EXPECT_THAT(ObjWithMtlError(obj, "mesh.mtl", "bump b.png\nnewmtl a\n"),
              HasSubstr("mesh.mtl:1: `bump b.png`"));
}

// Assimp appends the name to the OBJ's folder as text: `/lib/mesh.mtl` is inside it.
TEST(MeshHeader, ChecksAnMtlNamedWithALeadingSlashInsideTheObjFolder) {
  std::string obj = kObjWithMaterial;
  obj.replace(obj.find("mesh.mtl"), 8, "/lib/mesh.mtl");
  EXPECT_THAT(ObjWithMtlError(obj, "lib/mesh.mtl", "map_Kd x.png\nnewmtl a\n"),
              HasSubstr("lib/mesh.mtl:1: `map_Kd x.png`"));
}

TEST(MeshHeader, RefusesOffCountsThatAreNotWholeNumbers) {
  EXPECT_THAT(MeshHeaderError("bad.off", "OFF\n4 x 6\n0 0 0\n"),
              HasSubstr("OFF counts `vertices faces edges` as whole numbers"));
  EXPECT_THAT(MeshHeaderError("big.off", "OFF\n400000 4 6\n0 0 0\n"),
              HasSubstr("header declares 400000 elements"));
}

}  // namespace
}  // namespace semloc::scenes
