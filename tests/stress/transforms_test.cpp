// The scene transforms of the stress suites.
#include "stress/transforms.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "stress/ambiguity_oracle.h"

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

}  // namespace
}  // namespace semloc::stress
