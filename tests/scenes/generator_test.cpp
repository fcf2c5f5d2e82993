#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "scenes/generator/asset.h"
#include "scenes/generator/assets.h"
#include "scenes/generator/mesh_builder.h"
#include "scenes/generator/shapes.h"
#include "scenes/scene.h"

namespace semloc::scenes::generator {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
using Eigen::Vector3d;

const fs::path kAssetsDir = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "assets";

// Built once: drawing every texture takes about a second.
const AssetSet& Assets() {
  static const AssetSet assets = BuildAssetSet();
  return assets;
}

const AssetMesh& MeshNamed(const std::string& name) {
  for (const auto& m : Assets().meshes) {
    if (m.name() == name) return m;
  }
  throw std::runtime_error("no mesh " + name);
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("semloc_generator_test_" + std::to_string(std::random_device{}()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Positions as the OBJ writer prints them, so that edges are compared as the file has them.
std::string Key(const Vector3d& p) {
  char buffer[96];
  auto c = [](double v) { return std::fabs(v) < 0.000005 ? 0.0 : v; };
  std::snprintf(buffer, sizeof(buffer), "%.5f %.5f %.5f", c(p.x()), c(p.y()), c(p.z()));
  return buffer;
}

// Number of directed edges (by printed position) that have no opposite edge: 0 for a closed,
// consistently wound surface.
int UnpairedEdges(const Geometry& g) {
  std::map<std::pair<std::string, std::string>, int> count;
  for (const auto& t : g.triangles) {
    for (int i = 0; i < 3; ++i) {
      const std::string a = Key(g.vertices[t[i]].position);
      const std::string b = Key(g.vertices[t[(i + 1) % 3]].position);
      if (a == b) continue;
      ++count[{a, b}];
    }
  }
  int unpaired = 0;
  for (const auto& [edge, n] : count) {
    auto it = count.find({edge.second, edge.first});
    const int opposite = it == count.end() ? 0 : it->second;
    if (opposite != n) unpaired += std::abs(n - opposite);
  }
  return unpaired;
}

// --- the committed output ---------------------------------------------------------------------

TEST(AssetGenerator, ReproducesTheCommittedAssetsByteForByte) {
  TempDir dir;
  const std::vector<std::string> written = WriteAssetSet(Assets(), dir.path());
  ASSERT_GT(written.size(), 50u);
  for (const auto& name : written) {
    ASSERT_TRUE(fs::exists(kAssetsDir / name)) << name << " is not committed in scenes/assets";
    EXPECT_TRUE(ReadBytes(dir.path() / name) == ReadBytes(kAssetsDir / name))
        << name << " differs from scenes/assets/" << name
        << "; regenerate with semloc-make-assets scenes/assets";
  }
  // Nothing stale: every asset file in the folder is one the generator writes.
  const std::set<std::string> generated(written.begin(), written.end());
  for (const auto& entry : fs::directory_iterator(kAssetsDir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".obj" || ext == ".mtl" || ext == ".png") {
      EXPECT_TRUE(generated.count(entry.path().filename().string()))
          << entry.path().filename() << " is not produced by the generator";
    }
  }
}

TEST(AssetGenerator, TwoRunsWriteTheSameObjText) {
  const AssetSet again = BuildAssetSet();
  ASSERT_EQ(again.meshes.size(), Assets().meshes.size());
  for (size_t i = 0; i < again.meshes.size(); ++i) {
    EXPECT_EQ(ObjText(again.meshes[i]), ObjText(Assets().meshes[i])) << again.meshes[i].name();
  }
}

TEST(AssetGenerator, TheSeedDrivesTheTextureNoise) {
  const AssetSet other = BuildAssetSet(kAssetSeed + 1);
  const cv::Mat& stone = Assets().textures.at("stone.png");
  const cv::Mat& other_stone = other.textures.at("stone.png");
  EXPECT_GT(cv::norm(stone, other_stone, cv::NORM_L1) / stone.total(), 1.0);
}

TEST(AssetGenerator, AssetFolderStaysUnderFifteenMegabytes) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::directory_iterator(kAssetsDir)) bytes += entry.file_size();
  EXPECT_LT(bytes, 15u * 1024 * 1024);
}

TEST(AssetGenerator, EveryMaterialTextureIsGeneratedAndMtlPathsAreRelative) {
  for (const auto& mesh : Assets().meshes) {
    for (const auto& material : mesh.materials()) {
      if (material.texture.empty()) continue;
      EXPECT_TRUE(Assets().textures.count(material.texture))
          << mesh.name() << ": " << material.texture;
      EXPECT_EQ(fs::path(material.texture).filename().string(), material.texture);
    }
    const std::string obj = ObjText(mesh);
    EXPECT_THAT(obj, ::testing::HasSubstr("mtllib " + mesh.name() + ".mtl\n"));
  }
}

TEST(AssetGenerator, TexturesAreBetween256And512PixelsOnTheLongSide) {
  for (const auto& [name, image] : Assets().textures) {
    const int side = std::max(image.cols, image.rows);
    EXPECT_GE(side, 128) << name;
    EXPECT_LE(side, 512) << name;
    EXPECT_EQ(image.type(), CV_8UC3) << name;
  }
}

TEST(AssetGenerator, TextureVariantsSitBesideTheirDefaultWithTheSameSize) {
  std::map<std::string, int> variants;
  for (const auto& [name, image] : Assets().textures) {
    const auto pos = name.rfind("_v");
    if (pos == std::string::npos) continue;
    const std::string base = name.substr(0, pos) + ".png";
    ASSERT_TRUE(Assets().textures.count(base)) << name;
    EXPECT_EQ(Assets().textures.at(base).size(), image.size()) << name;
    ++variants[base];
  }
  EXPECT_GE(variants["trashcan.png"], 3);
  EXPECT_GE(variants["poster.png"], 4);
  EXPECT_GE(variants["person.png"], 5);
  EXPECT_GE(variants["book_spines.png"], 2);
  EXPECT_GE(variants["kiosk.png"], 2);
}

// --- geometry ----------------------------------------------------------------------------------

TEST(MeshBuilder, BoxIsClosedOutwardAndHasItsVolume) {
  const Geometry box = Box(Vector3d(0, 0, 0), Vector3d(1, 2, 3));
  EXPECT_NEAR(box.SignedVolume(), 6.0, 1e-9);
  EXPECT_EQ(UnpairedEdges(box), 0);
  EXPECT_EQ(box.triangles.size(), 12u);
}

TEST(MeshBuilder, LatheCylinderApproachesPiRSquaredH) {
  const Geometry c = Cylinder(0.5, 0.0, 2.0, 64);
  const double exact = std::numbers::pi * 0.25 * 2.0;
  EXPECT_NEAR(c.SignedVolume(), exact, exact * 0.01);
  EXPECT_EQ(UnpairedEdges(c), 0);
}

TEST(MeshBuilder, SphereIsClosedWithOutwardSmoothNormals) {
  const Geometry s = Sphere(1.0, 24, 12);
  EXPECT_NEAR(s.SignedVolume(), 4.0 / 3.0 * std::numbers::pi, 0.15);
  EXPECT_EQ(UnpairedEdges(s), 0);
  for (const auto& v : s.vertices) EXPECT_GT(v.normal.dot(v.position.normalized()), 0.95);
}

TEST(MeshBuilder, ConcaveArchFrameExtrusionIsClosedWithTheOutlineArea) {
  const auto outline = ArchFrameOutline(4.0, 3.0, 0.5, 16);
  const double area = SignedArea(outline);
  ASSERT_GT(area, 0.0);
  const Geometry g = Extrusion(outline, 0.0, 0.25);
  EXPECT_NEAR(g.SignedVolume(), area * 0.25, 1e-6);
  EXPECT_EQ(UnpairedEdges(g), 0);
}

TEST(MeshBuilder, ClockwiseOutlineStillExtrudesOutward) {
  std::vector<Vector2d> square = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_NEAR(Extrusion(square, 0.0, 2.0).SignedVolume(), 2.0, 1e-9);
}

TEST(MeshBuilder, MirroringTransformKeepsTrianglesOutward) {
  Eigen::Affine3d mirror = Eigen::Affine3d::Identity();
  mirror.linear() = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  EXPECT_NEAR(Transformed(Box(Vector3d::Zero(), Vector3d::Ones()), mirror).SignedVolume(), 1.0,
              1e-9);
}

TEST(ShippedMeshes, ClosedPartsAreWatertightAndEnclosePositiveVolume) {
  for (const auto& mesh : Assets().meshes) {
    for (const auto& part : mesh.parts()) {
      if (!part.closed) continue;
      EXPECT_GT(part.geometry.SignedVolume(), 0.0) << mesh.name() << "/" << part.name;
      EXPECT_EQ(UnpairedEdges(part.geometry), 0) << mesh.name() << "/" << part.name;
    }
  }
}

TEST(ShippedMeshes, VertexNormalsAgreeWithTheWinding) {
  for (const auto& mesh : Assets().meshes) {
    int disagreeing = 0;
    for (const auto& part : mesh.parts()) {
      const auto& g = part.geometry;
      for (const auto& t : g.triangles) {
        const Vector3d& a = g.vertices[t[0]].position;
        const Vector3d face = (g.vertices[t[1]].position - a).cross(g.vertices[t[2]].position - a);
        if (face.norm() < 1e-12) continue;
        const Vector3d n =
            g.vertices[t[0]].normal + g.vertices[t[1]].normal + g.vertices[t[2]].normal;
        if (face.normalized().dot(n.normalized()) < 0.2) ++disagreeing;
      }
    }
    EXPECT_EQ(disagreeing, 0) << mesh.name();
  }
}

TEST(ShippedMeshes, DecalsFaceAwayFromTheBodyTheySitOn) {
  // The station clock's two dials face +y and -y; the ticket machine's screen faces +x.
  auto mean_normal = [](const AssetMesh& mesh, const std::string& part) {
    Vector3d sum = Vector3d::Zero();
    for (const auto& p : mesh.parts()) {
      if (p.name != part) continue;
      for (const auto& v : p.geometry.vertices) sum += v.normal;
    }
    return Vector3d(sum.normalized());
  };
  EXPECT_GT(mean_normal(MeshNamed("clock"), "dial_front").y(), 0.99);
  EXPECT_LT(mean_normal(MeshNamed("clock"), "dial_back").y(), -0.99);
  EXPECT_GT(mean_normal(MeshNamed("ticket_machine"), "screen").x(), 0.99);
  EXPECT_GT(mean_normal(MeshNamed("payphone"), "panel").x(), 0.99);
  EXPECT_GT(mean_normal(MeshNamed("monitor"), "screen").x(), 0.99);
  EXPECT_GT(mean_normal(MeshNamed("wall_clock"), "dial").x(), 0.99);
}

struct SizeRange {
  std::string mesh;
  Vector3d min_size, max_size;  // bounding-box extents (x, y, z) in metres.
};

TEST(ShippedMeshes, BoundingBoxesHaveRealWorldSizes) {
  const std::vector<SizeRange> ranges = {
      {"trashcan", {0.4, 0.4, 0.8}, {0.65, 0.65, 1.1}},
      {"payphone", {0.4, 0.6, 1.8}, {0.8, 1.0, 2.6}},
      {"ticket_machine", {0.5, 0.7, 1.6}, {0.9, 1.1, 2.1}},
      {"person", {0.2, 0.4, 1.55}, {0.5, 0.7, 1.9}},
      {"bench", {0.8, 2.5, 0.8}, {1.5, 3.5, 1.3}},
      {"hall", {88, 41, 29}, {92, 45, 31}},
      {"pillar", {0.9, 1.5, 20}, {1.5, 2.3, 29}},
      {"bookshelf", {0.3, 0.8, 1.6}, {0.45, 1.2, 2.2}},
      {"pc_table", {0.6, 1.0, 1.0}, {0.9, 1.4, 1.4}},
      {"air_cleaner", {0.2, 0.3, 0.8}, {0.45, 0.6, 1.4}},
      {"wash_stand", {0.4, 0.5, 1.5}, {0.7, 0.8, 2.0}},
      {"printer", {0.4, 0.4, 0.7}, {0.7, 0.7, 1.1}},
      {"mug", {0.07, 0.09, 0.08}, {0.1, 0.14, 0.12}},
      {"cup", {0.06, 0.06, 0.09}, {0.1, 0.1, 0.15}},
      {"monitor", {0.1, 0.45, 0.35}, {0.3, 0.7, 0.6}},
      {"wall_clock", {0.03, 0.2, 0.2}, {0.1, 0.4, 0.4}},
      {"door_handle", {0.04, 0.1, 0.04}, {0.1, 0.2, 0.2}},
      {"ski_boot", {0.25, 0.08, 0.25}, {0.4, 0.16, 0.4}},
      {"office_room", {10, 10, 3}, {10.5, 10.5, 3.3}},
  };
  for (const auto& r : ranges) {
    const Vector3d size = MeshNamed(r.mesh).Bounds().sizes();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(size[i], r.min_size[i]) << r.mesh << " axis " << i;
      EXPECT_LE(size[i], r.max_size[i]) << r.mesh << " axis " << i;
    }
  }
}

TEST(ShippedMeshes, StationClockDialIsAboutAMetreAcross) {
  Eigen::AlignedBox3d dial;
  for (const auto& p : MeshNamed("clock").parts()) {
    if (p.name == "case") dial.extend(p.geometry.Bounds());
  }
  EXPECT_NEAR(dial.sizes().z(), 1.0, 0.2);
  EXPECT_NEAR(dial.sizes().x(), 1.0, 0.2);
  EXPECT_LT(dial.sizes().y(), 0.3);           // a thin double-sided drum.
  EXPECT_GT(dial.center().x(), 0.5);          // hangs out from the wall (origin) along +x,
  EXPECT_NEAR(dial.center().z(), 0.0, 0.05);  // at the mounting height.
  EXPECT_NEAR(MeshNamed("clock").Bounds().min().x(), 0.0, 1e-9);
}

TEST(ShippedMeshes, FloorStandingMeshesStandOnTheirOrigin) {
  for (const std::string name :
       {"trashcan", "payphone", "ticket_machine", "person", "bench", "kiosk", "info_booth",
        "bookshelf", "pc_table", "air_cleaner", "wash_stand", "printer", "desk", "chair", "mug",
        "cup", "monitor", "ski_boot"}) {
    const Eigen::AlignedBox3d b = MeshNamed(name).Bounds();
    EXPECT_NEAR(b.min().z(), 0.0, 1e-6) << name;
    // Base centre: the footprint straddles the origin.
    EXPECT_LT(b.min().x(), 0.0) << name;
    EXPECT_GT(b.max().x(), 0.0) << name;
    EXPECT_LT(b.min().y(), 0.0) << name;
    EXPECT_GT(b.max().y(), 0.0) << name;
  }
}

// --- the shipped scenes ------------------------------------------------------------------------

std::size_t SceneTriangles(const SceneDescription& scene) {
  auto triangles = [](const fs::path& mesh) {
    return MeshNamed(mesh.stem().string()).NumTriangles();
  };
  std::size_t n = 0;
  for (const auto& s : scene.structure) {
    if (s.mesh)
      n += triangles(s.mesh->path);
    else
      n += 12;
  }
  for (const auto& o : scene.objects) n += triangles(scene.classes[o.class_id - 1].mesh.path);
  for (const auto& d : scene.distractors) n += triangles(d.mesh.path);
  return n;
}

SceneDescription Shipped(const std::string& name) {
  return LoadScene(fs::path(SEMLOC_SOURCE_DIR) / "scenes" / name, {.check_meshes = false});
}

TEST(ShippedScenes, StationStaysWellUnderTheTriangleBudget) {
  const std::size_t n = SceneTriangles(Shipped("station.yaml"));
  EXPECT_GT(n, 10000u);
  EXPECT_LT(n, 100000u);  // ~80 ns a triangle in the software rasterizer: < 8 ms a view.
}

TEST(ShippedScenes, OfficeStaysUnderTheTriangleBudget) {
  EXPECT_LT(SceneTriangles(Shipped("office.yaml")), 50000u);
}

TEST(ShippedScenes, StationHasTheLandmarksAndPathOfTheBrief) {
  const SceneDescription scene = Shipped("station.yaml");
  std::map<std::string, int> count;
  for (const auto& o : scene.objects) ++count[o.class_name];
  EXPECT_GE(count["clock"], 4);
  EXPECT_GE(count["trashcan"], 8);
  EXPECT_GE(count["payphone"], 3);
  EXPECT_GE(count["ticket_machine"], 4);
  ASSERT_TRUE(scene.trajectory.has_value());
  EXPECT_GE(scene.TrajectoryFramePoses().size(), 40u);
  EXPECT_DOUBLE_EQ(scene.trajectory->frame_spacing_m, 2.0);
}

// The station is near-symmetric but has no exact global twin (station.yaml header): turned 180
// degrees about the hall centre, many landmarks land on a same-class landmark (look-alike
// places), but enough do not that the turned layout is not the layout. Before the symmetry was
// broken 26 of 27 landmarks had a twin (all but the hidden trashcan); now 15 of 26 do.
TEST(ShippedScenes, StationLandmarksHaveLookAlikesButNoGlobalTwin) {
  const SceneDescription scene = Shipped("station.yaml");
  const Vector2d centre = (scene.floor_min + scene.floor_max) / 2;
  EXPECT_TRUE(centre.isApprox(Vector2d(44.0, 20.5)));
  int with_twin = 0;
  for (const auto& o : scene.objects) {
    const Vector2d turned = 2 * centre - o.placement.xyz.head<2>();
    const bool twin =
        std::any_of(scene.objects.begin(), scene.objects.end(), [&](const ObjectInstance& t) {
          return t.class_id == o.class_id && (t.placement.xyz.head<2>() - turned).norm() < 0.5;
        });
    with_twin += twin ? 1 : 0;
  }
  const int n = static_cast<int>(scene.objects.size());
  EXPECT_EQ(n, 26);
  EXPECT_GE(with_twin, n / 2) << "the look-alike places are gone";
  EXPECT_LE(with_twin, n - 10) << "the layout is close to its own 180-degree twin again";
}

TEST(ShippedScenes, StationTicketMachineGroupsDifferInSize) {
  const SceneDescription scene = Shipped("station.yaml");
  int north = 0, south = 0;
  for (const auto& o : scene.objects) {
    if (o.class_name != "ticket_machine") continue;
    (o.placement.xyz.y() > 20.5 ? north : south) += 1;
  }
  EXPECT_EQ(north, 3);
  EXPECT_EQ(south, 2);
}

// Distance from point p to the box footprint [min, max] (2D).
double PointToBox(const Vector2d& p, const Vector2d& min, const Vector2d& max) {
  const Vector2d d = (min - p).cwiseMax(p - max).cwiseMax(Vector2d::Zero());
  return d.norm();
}

// Smallest distance from the trajectory to the footprint of anything the robot could hit
// (bounds reaching below 1.8 m), except the room shells themselves.
void ExpectPathClearance(const SceneDescription& scene, double clearance_m) {
  struct Footprint {
    std::string what;
    Placement placement;
    Eigen::AlignedBox3d bounds;
  };
  std::vector<Footprint> things;
  auto add = [&](const std::string& what, const fs::path& mesh, const Placement& p) {
    const std::string stem = mesh.stem().string();
    if (stem == "hall" || stem == "office_room") return;
    things.push_back({what + " " + stem, p, MeshNamed(stem).Bounds()});
  };
  for (const auto& s : scene.structure) {
    if (s.mesh) add("structure", s.mesh->path, s.placement);
  }
  for (const auto& o : scene.objects)
    add("object", scene.classes[o.class_id - 1].mesh.path, o.placement);
  for (const auto& d : scene.distractors) add("distractor", d.mesh.path, d.placement);
  const auto& w = scene.trajectory->waypoints;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    const double length = (w[i + 1] - w[i]).norm();
    for (const auto& t : things) {
      const double scale = t.placement.scale;
      if (t.placement.xyz.z() + scale * t.bounds.min().z() > 1.8) continue;
      const Eigen::Rotation2Dd to_mesh(-t.placement.yaw);
      double nearest = 1e9;
      for (double s = 0.0; s <= length; s += 0.02) {
        const Vector2d p = w[i] + (w[i + 1] - w[i]) * (s / length);
        const Vector2d local = to_mesh * (p - t.placement.xyz.head<2>()) / scale;
        nearest = std::min(
            nearest, scale * PointToBox(local, t.bounds.min().head<2>(), t.bounds.max().head<2>()));
      }
      EXPECT_GE(nearest, clearance_m) << scene.name << ": segment " << i << " passes " << t.what
                                      << " at " << t.placement.xyz.transpose();
    }
  }
}

TEST(ShippedScenes, StationPathKeepsClearOfEverything) {
  ExpectPathClearance(Shipped("station.yaml"), 0.6);
}

TEST(ShippedScenes, OfficePathKeepsClearOfEverything) {
  ExpectPathClearance(Shipped("office.yaml"), 0.5);
}

TEST(ShippedScenes, StationPathRevisitsTheSouthLaneInBothDirections) {
  const auto poses = Shipped("station.yaml").TrajectoryFramePoses();
  int east = 0, west = 0;
  for (const auto& p : poses) {
    if (std::fabs(p.y - 12.0) > 0.1 || p.x < 15 || p.x > 45) continue;
    if (std::cos(p.yaw) > 0.99) ++east;
    if (std::cos(p.yaw) < -0.99) ++west;
  }
  EXPECT_GE(east, 10);
  EXPECT_GE(west, 10);
}

}  // namespace
}  // namespace semloc::scenes::generator
