// Seed 002's generated views: each looks at a seed-002 object, with labelled boxes and the
// tilting laser registered into the image.
#include "harness/multimodal_views.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace semloc::harness {
namespace {

TEST(MultimodalViews, EachViewSeesASeed002ObjectWithLaserPoints) {
  scenes::SceneDescription office =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
  MultimodalViewOptions options;
  options.scenes = 2;
  options.views_per_scene = 3;
  int views = 0, views_with_object = 0;
  std::vector<std::uint8_t> first_rgb;
  GenerateMultimodalViews(office, options, [&](const MultimodalView& view) {
    ++views;
    if (first_rgb.empty()) first_rgb = view.image.rgb.data;
    bool object = false;
    for (const CameraLandmarkAnnotation& l : view.annotations.landmarks) {
      bool seed002 = false;
      for (const char* c : kSeed002Classes) seed002 = seed002 || l.class_name == c;
      if (seed002 && l.visible_pixels >= 100) object = true;
      if (seed002 && l.visible_pixels > 0 && std::getenv("SEMLOC_PRINT_VIEWS")) {
        std::printf("scene %d view %d: %s %d px (%.2f) box [%d %d %d %d]\n", view.scene, view.view,
                    l.class_name.c_str(), l.visible_pixels, l.visible_fraction, l.box[0], l.box[1],
                    l.box[2], l.box[3]);
      }
    }
    views_with_object += object;
    EXPECT_GT(view.laser.pixels.size(), 3000u) << "scene " << view.scene << " view " << view.view;
  });
  EXPECT_EQ(views, 6);
  EXPECT_GE(views_with_object, 5);
  // Deterministic: the same options give the same first image.
  std::vector<std::uint8_t> again;
  options.scenes = 1;
  options.views_per_scene = 1;
  GenerateMultimodalViews(office, options,
                          [&](const MultimodalView& view) { again = view.image.rgb.data; });
  EXPECT_EQ(again, first_rgb);
}

// Views are aimed class first, so every class a scene has is looked at, and the door handle
// from close enough to span the 24 px the evaluation seeks.
TEST(MultimodalViews, EveryClassIsAimedAtAndTheHandleFromClose) {
  scenes::SceneDescription office =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
  MultimodalViewOptions options;
  options.scenes = 1;
  options.views_per_scene = 18;
  std::map<std::string, int> aimed;
  int handle_views = 0, handle_boxes_24px = 0;
  GenerateMultimodalViews(office, options, [&](const MultimodalView& view) {
    ++aimed[view.target_class];
    if (view.target_class != "door_handle") return;
    ++handle_views;
    for (const CameraLandmarkAnnotation& l : view.annotations.landmarks) {
      if (l.instance_id != view.target_instance_id) continue;
      const int smaller_side = std::min(l.box[2] - l.box[0], l.box[3] - l.box[1]) + 1;
      handle_boxes_24px += smaller_side >= 24;
    }
  });
  EXPECT_GE(aimed.size(), 5u);  // ski boots are 0..3 per scene; the other five always there.
  for (const auto& [name, count] : aimed) EXPECT_GE(count, 1) << name;
  ASSERT_GE(handle_views, 1);
  EXPECT_EQ(handle_boxes_24px, handle_views);
}

TEST(MultimodalViews, RejectsAClassDistanceForAnUnknownClass) {
  MultimodalViewOptions options;
  options.class_distance_m["sofa"] = {1.0, 0.5};
  const std::string v = options.Validate();
  EXPECT_NE(v.find("MultimodalViewOptions.class_distance_m: key 'sofa': must be one of mug"),
            std::string::npos)
      << v;
  EXPECT_NE(v.find("MultimodalViewOptions.class_distance_m.sofa.min_m = 1: must be > 0 and <= "
                   "max_m (metres)"),
            std::string::npos)
      << v;
}

}  // namespace
}  // namespace semloc::harness
