// Seed 001's recognizer on rendered office views: training views, a held-out view, `locate`.
#include "harness/feature_training.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "harness/locate_job.h"
#include "harness/scene_file.h"
#include "recognition/object_database.h"
#include "recognition/recognizer.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

const fs::path kOffice = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "office.yaml";

// The office's camera at half its size: a quarter of the pixels to render and describe.
PanoramaCamera HalfSizeCamera(const scenes::SceneDescription& scene) {
  PanoramaCamera camera = scene.sensors.panorama;
  camera.width /= 2;
  camera.height /= 2;
  return camera;
}

// The printers and the wash stand from a coarse ring: quick to render, enough to recognize.
TrainingViewOptions FewViews() {
  TrainingViewOptions views;
  views.min_pixels = 600;  // a quarter of the default, for the half-size camera.
  views.classes = {"printer", "wash_stand"};
  views.angle_step_deg = 20.0;
  views.max_angle_deg = 60.0;
  views.distances_m = {2.0, 3.0};
  return views;
}

TEST(TrainingViews, AlternateBetweenTrainingAndHeldOutAndAreMaskedCrops) {
  const SceneFile office = LoadSceneFile(kOffice);
  const TrainingSet set =
      RenderTrainingViews(office.scene, HalfSizeCamera(office.scene), FewViews());
  ASSERT_GE(set.train.size(), 6u);
  ASSERT_GE(set.held_out.size(), 6u);
  EXPECT_LE(std::abs(static_cast<int>(set.train.size()) - static_cast<int>(set.held_out.size())),
            3);
  for (const recognition::TrainingView& view : set.train) {
    EXPECT_EQ(view.mask.width, view.rgb.width);
    int on = 0;
    for (std::uint8_t m : view.mask.data) on += m != 0 ? 1 : 0;
    EXPECT_GE(on, FewViews().min_pixels);
    // The centre column is the map position's: inside the crop.
    EXPECT_GT(view.centre_x, 0.0f);
    EXPECT_LT(view.centre_x, static_cast<float>(view.rgb.width));
  }
}

TEST(TrainingViews, AnUnknownClassIsNamed) {
  const SceneFile office = LoadSceneFile(kOffice);
  TrainingViewOptions views = FewViews();
  views.classes = {"piano"};
  try {
    RenderTrainingViews(office.scene, HalfSizeCamera(office.scene), views);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("TrainingViewOptions.classes = piano: a class of "
                                               "scene 'office-lab'"));
  }
}

// Seed 001's test: a trained object found in a view it was not trained on, at the right
// bearing. The held-out views lie halfway between two training viewpoints, 20 degrees apart.
// Monitors, which the test path sees most often; deeper objects (bookshelves, printers) are off
// by 0.4-2 degrees from such viewpoints (docs/recognition.md).
TEST(FeatureTraining, TrainedObjectsAreFoundInHeldOutViewsWithinHalfADegree) {
  const SceneFile office = LoadSceneFile(kOffice);
  FeatureTrainingOptions options;
  options.views = FewViews();
  options.views.classes = {"monitor"};
  options.views.distances_m = {2.5};
  options.views.angle_step_deg = 10.0;
  options.views.min_pixels = TrainingViewOptions{}.min_pixels;  // the full-size camera's.
  const FeatureTrainingResult trained =
      TrainFeatureDatabase(office.scene, office.scene.sensors.panorama, options);
  EXPECT_EQ(trained.database.scene_name, "office-lab");
  EXPECT_GT(trained.database.stats.case3, 0);
  const recognition::ExtractorKind kind = trained.database.extractor;
  const recognition::Recognizer recognizer(trained.database, recognition::MakeExtractor(kind));
  sim::Simulator simulator(office.scene, {.compute_visible_fraction = false});
  std::vector<double> errors_deg;
  const size_t n = trained.views.held_out.size();
  for (size_t i = 0; i < n; ++i) {
    const sim::RenderedFrame frame =
        simulator.Render(trained.views.held_out_poses[i], office.scene.sensors.panorama);
    double best = kPi;
    for (const auto& r : recognizer.Recognize(frame.panorama.rgb, frame.panorama.camera)) {
      if (r.class_id != trained.views.held_out[i].class_id) continue;
      best = std::min(best, std::abs(WrapAngle(r.bearing - trained.views.held_out_bearings[i])));
    }
    errors_deg.push_back(RadToDeg(best));
  }
  ASSERT_GE(n, 8u);
  std::sort(errors_deg.begin(), errors_deg.end());
  // Every held-out view is recognized; three in four within half a degree.
  EXPECT_LE(errors_deg[3 * n / 4 - 1], 0.5) << ::testing::PrintToString(errors_deg);
  EXPECT_LE(errors_deg.back(), 2.0) << ::testing::PrintToString(errors_deg);
}

// `semloc locate` (seed 001 sec. 5) with the default G-RIF database, from four poses off the
// training rings and the test path, across the room. The worst pose's error moves by about a
// centimetre with the image noise's draws (0.105 m at (3, 7.5) with the row-seeded noise), so
// the bound is 12 cm.
TEST(Locate, FindsFourOfficePosesWithinTwelveCentimetresAndOneDegree) {
  const SceneFile office = LoadSceneFile(kOffice);
  const fs::path db = fs::temp_directory_path() / "semloc_locate_test" / "office.db";
  fs::create_directories(db.parent_path());
  recognition::WriteObjectDatabase(
      TrainFeatureDatabase(office.scene, office.scene.sensors.panorama, {}).database, db);
  for (const Pose2& pose : {Pose2{2.5, 2.5, DegToRad(30.0)}, Pose2{7.0, 7.0, DegToRad(-160.0)},
                            Pose2{3.0, 7.5, DegToRad(-60.0)}, Pose2{7.5, 2.5, DegToRad(120.0)}}) {
    LocateJobOptions options;
    options.scene = kOffice;
    options.pose = pose;
    options.database.file = db;
    const LocateSummary s = RunLocateJob(options);
    EXPECT_LE(s.position_error_m, 0.12) << pose.x << "," << pose.y;
    EXPECT_LE(s.heading_error_deg, 1.0) << pose.x << "," << pose.y;
    EXPECT_GE(s.objects.size(), 3u) << pose.x << "," << pose.y;
  }
}

}  // namespace
}  // namespace semloc::harness
