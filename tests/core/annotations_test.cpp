#include "core/annotations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/angles.h"
#include "core/error.h"

namespace semloc {
namespace {

TEST(Annotations, JsonRoundTripsEveryField) {
  FrameAnnotations a;
  a.pose = {10.0, 20.0, DegToRad(30)};
  a.camera_height = 1.6;
  a.camera.width = 2048;
  a.camera.height = 512;
  a.camera.model = PanoramaModel::kEquirectangular;
  a.landmarks.push_back(
      {3, "clock", DegToRad(41.2), DegToRad(12.5), 17.3, {2040, 10, 5, 40}, 0.93, 120});
  const std::string json = AnnotationsToJson(a);
  EXPECT_THAT(json, ::testing::HasSubstr("\"bearing_deg\""));
  const FrameAnnotations b = AnnotationsFromJson(json, "x.json");
  EXPECT_NEAR(b.pose.yaw, a.pose.yaw, 1e-12);
  EXPECT_EQ(b.camera.model, PanoramaModel::kEquirectangular);
  ASSERT_EQ(b.landmarks.size(), 1u);
  EXPECT_EQ(b.landmarks[0].class_name, "clock");
  EXPECT_NEAR(b.landmarks[0].bearing, DegToRad(41.2), 1e-12);
  EXPECT_EQ(b.landmarks[0].box, (std::array<int, 4>{2040, 10, 5, 40}));
  EXPECT_EQ(AnnotationsToJson(b), json);
}

TEST(Annotations, MalformedJsonNamesTheSource) {
  try {
    AnnotationsFromJson("{\"pose\": 3}", "frames/000001.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("frames/000001.json: malformed annotations"));
  }
}

}  // namespace
}  // namespace semloc
