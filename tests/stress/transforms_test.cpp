// The scene transforms of the stress suites.
#include "stress/transforms.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "stress/ambiguity_oracle.h"
#include "stress/transform_registry.h"

namespace semloc::stress {
namespace {

const scenes::SceneDescription& Station() {
  static const scenes::SceneDescription station =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/station.yaml");
  return station;
}

TEST(Lattice, ReplacesTheLandmarksByAGridOfOneClass) {
  LatticeSpec spec;
  spec.class_name = "trashcan";
  spec.rows = 2;
  spec.cols = 3;
  spec.spacing_m = {5.0, 4.0};
  spec.centre = {44.0, 20.5};
  const scenes::SceneDescription lattice = Lattice(Station(), spec);
  ASSERT_EQ(lattice.objects.size(), 6u);
  EXPECT_EQ(lattice.objects[0].placement.xyz, Eigen::Vector3d(39.0, 18.5, 0.0));
  EXPECT_EQ(lattice.objects[5].placement.xyz, Eigen::Vector3d(49.0, 22.5, 0.0));
  for (size_t i = 0; i < lattice.objects.size(); ++i) {
    EXPECT_EQ(lattice.objects[i].class_name, "trashcan");
    EXPECT_EQ(lattice.objects[i].instance_id, static_cast<int>(i) + 1);
  }
  EXPECT_EQ(lattice.distractors.size(), Station().distractors.size());  // the hall stays.
}

TEST(Lattice, ItsMapHasAsManyAliasesAsTheLatticeHasTurnSymmetries) {
  // Without occlusion (every landmark seen), a 3 x 3 square lattice has 4 aliases of a pose
  // and a 2 x 3 one 2: its rotations about the centre that map the lattice onto itself.
  for (const auto& [rows, symmetries] : {std::pair<int, int>{3, 4}, {2, 2}}) {
    LatticeSpec spec;
    spec.class_name = "trashcan";
    spec.rows = rows;
    spec.cols = 3;
    spec.centre = {44.0, 20.5};
    const scenes::SceneDescription lattice = Lattice(Station(), spec);
    const ObjectMap map = lattice.MakeObjectMap();
    std::vector<Eigen::Vector2d> cells;
    for (double x = 36.1; x < 52.0; x += 0.2) {
      for (double y = 12.6; y < 28.5; y += 0.2) cells.push_back({x, y});
    }
    AmbiguityOracleOptions options;
    options.cell_m = 0.2;
    options.bearing_tolerance_deg = 3.0;
    const AmbiguityOracle oracle(
        map, cells, [](const Eigen::Vector2d&, const Landmark&) { return true; }, options);
    const AliasSet set = oracle.Aliases({45.3, 18.9, 0.35});
    EXPECT_EQ(static_cast<int>(set.clusters.size()), symmetries) << rows << " rows";
  }
}

TEST(Lattice, RefusesAnUnknownClassAndBadCountsNamingEach) {
  LatticeSpec spec;
  spec.class_name = "teapot";
  spec.rows = 0;
  spec.spacing_m = {0.0, 1.0};
  EXPECT_THAT([&] { Lattice(Station(), spec); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr("LatticeSpec.class_name = teapot: expected a class"),
                  ::testing::HasSubstr("LatticeSpec.rows = 0: must be >= 1"),
                  ::testing::HasSubstr("LatticeSpec.spacing_m = 0"))));
}

std::vector<Eigen::Vector3d> Positions(const scenes::SceneDescription& scene) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& o : scene.objects) p.push_back(o.placement.xyz);
  return p;
}

TEST(RemoveLandmarks, ALargerCountRemovesASupersetForTheSameSeed) {
  const auto few = Positions(RemoveLandmarks(Station(), 3, 7));
  const auto many = Positions(RemoveLandmarks(Station(), 6, 7));
  EXPECT_EQ(few.size(), Station().objects.size() - 3);
  EXPECT_EQ(many.size(), Station().objects.size() - 6);
  for (const Eigen::Vector3d& p : many) {
    EXPECT_NE(std::find(few.begin(), few.end(), p), few.end());  // kept by 6 -> kept by 3.
  }
  EXPECT_EQ(RemoveLandmarks(Station(), 0, 7).objects.size(), Station().objects.size());
}

TEST(MoveLandmarks, MovesExactlyCountLandmarksByTheDistance) {
  const auto moved = MoveLandmarks(Station(), 4, 3.0, 11);
  int changed = 0;
  for (size_t i = 0; i < moved.objects.size(); ++i) {
    const Eigen::Vector3d d = moved.objects[i].placement.xyz - Station().objects[i].placement.xyz;
    if (d.norm() == 0.0) continue;
    ++changed;
    EXPECT_NEAR(d.head<2>().norm(), 3.0, 1e-9);
    EXPECT_EQ(d.z(), 0.0);
  }
  EXPECT_EQ(changed, 4);
}

TEST(SwapLandmarks, TradesPlacesBetweenClasses) {
  const auto swapped = SwapLandmarks(Station(), 2, 3);
  int changed = 0;
  for (size_t i = 0; i < swapped.objects.size(); ++i) {
    changed += swapped.objects[i].placement.xyz != Station().objects[i].placement.xyz;
    EXPECT_EQ(swapped.objects[i].class_name, Station().objects[i].class_name);
  }
  EXPECT_EQ(changed, 4);
}

TEST(MismatchTransforms, RefuseMoreLandmarksThanTheSceneHas) {
  const int n = static_cast<int>(Station().objects.size());
  try {
    RemoveLandmarks(Station(), n + 1, 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("remove_landmarks.count = " + std::to_string(n + 1) +
                                     ": expected a count in [0, " + std::to_string(n) + "]"));
  }
}

TEST(AddObjects, PutsCopiesOfLandmarksNearThePathAndOffIt) {
  const auto added = AddObjects(Station(), 5, 4.0, 2);
  ASSERT_EQ(added.objects.size(), Station().objects.size() + 5);
  const std::vector<Pose2> path = Station().TrajectoryFramePoses();
  for (size_t i = Station().objects.size(); i < added.objects.size(); ++i) {
    double nearest = 1e9;
    for (const Pose2& p : path) {
      nearest = std::min(nearest, std::hypot(p.x - added.objects[i].placement.xyz.x(),
                                             p.y - added.objects[i].placement.xyz.y()));
    }
    EXPECT_GE(nearest, 1.5 - 1e-9);
    EXPECT_LE(nearest, 4.0 + 1e-9);
    EXPECT_EQ(added.objects[i].instance_id, static_cast<int>(i) + 1);
  }
}

TEST(Crowd, AddsStandingPeopleAsDistractors) {
  const auto crowd = Crowd(Station(), 7, 3.0, 5);
  ASSERT_EQ(crowd.distractors.size(), Station().distractors.size() + 7);
  EXPECT_EQ(crowd.distractors.back().mesh.path.filename(), "person.obj");
  EXPECT_EQ(crowd.objects.size(), Station().objects.size());
}

TEST(ApplyTransforms, WorldOnlyTransformsLeaveTheMapBehind) {
  const TransformCall symmetrize{.name = "symmetrize",
                                 .params = {{"centre", ParamValue{.numbers = {44.0, 20.5}}},
                                            {"what", ParamValue{.text = "landmarks"}}}};
  const TransformCall remove{.name = "remove_landmarks",
                             .params = {{"count", ParamValue{.numbers = {2.0}}}}};
  const TransformedScene t = ApplyTransforms(Station(), {symmetrize, remove}, 1);
  EXPECT_TRUE(t.mismatch);
  EXPECT_EQ(t.map.objects.size(), Symmetrize(Station(), {44.0, 20.5}).objects.size());
  EXPECT_EQ(t.world.objects.size(), t.map.objects.size() - 2);
  const TransformCall kidnap{.name = "kidnap",
                             .params = {{"step", ParamValue{.numbers = {12.0}}},
                                        {"jump_frames", ParamValue{.numbers = {5.0}}}}};
  const TransformedScene k = ApplyTransforms(Station(), {kidnap}, 1);
  EXPECT_FALSE(k.mismatch);
  EXPECT_EQ(*k.kidnap_step, 12);
  EXPECT_EQ(k.kidnap_jump_frames, 5);
}
TEST(Symmetrize, WithDistractorsMirrorsThemToo) {
  const Eigen::Vector2d centre(44.0, 20.5);
  const auto all = Symmetrize(Station(), centre, SymmetrizeWhat::kLandmarksAndDistractors);
  // Every distractor has its half-turn twin with the same mesh.
  for (const scenes::Distractor& d : all.distractors) {
    const Eigen::Vector2d twin = 2.0 * centre - d.placement.xyz.head<2>();
    const bool found = std::any_of(
        all.distractors.begin(), all.distractors.end(), [&](const scenes::Distractor& e) {
          return (e.placement.xyz.head<2>() - twin).norm() < 1e-9 && e.mesh.path == d.mesh.path;
        });
    EXPECT_TRUE(found) << d.mesh.path << " at " << d.placement.xyz.transpose();
  }
  EXPECT_EQ(Symmetrize(Station(), centre).distractors.size(), Station().distractors.size());
}

}  // namespace
}  // namespace semloc::stress
