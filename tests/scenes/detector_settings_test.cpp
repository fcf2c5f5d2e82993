// The top-level `detector_settings: FILE` key: resolved like a mesh path, inherited through
// include, checked to exist with the meshes, written back by SceneToYaml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenes/scene.h"
#include "tests/scenes/scene_test_util.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace test_util;

// A scene without meshes, so only detector_settings has a file to check. Four lines.
const std::string kHeader =
    "format: semloc-scene/1\nname: tuned\nfloor: {min: [0, 0], max: [4, 4]}\nceiling_height: 3\n";

TEST(DetectorSettings, IsAbsentWhenTheSceneDoesNotNameOne) {
  TempDir dir;
  EXPECT_FALSE(LoadScene(dir.Write("plain.yaml", kHeader)).detector_settings.has_value());
}

TEST(DetectorSettings, ResolvesAgainstTheFolderOfTheSceneFile) {
  TempDir dir;
  const fs::path settings = dir.Write("tuned/detector.yaml", "soft: {}\n");
  const fs::path scene_file =
      dir.Write("scene.yaml", kHeader + "detector_settings: tuned/detector.yaml\n");
  const SceneDescription scene = LoadScene(scene_file);
  ASSERT_TRUE(scene.detector_settings.has_value());
  EXPECT_TRUE(scene.detector_settings->is_absolute());
  EXPECT_EQ(*scene.detector_settings, settings.lexically_normal());
}

TEST(DetectorSettings, UsesAnAbsolutePathAsItIs) {
  TempDir dir;
  const fs::path settings = dir.Write("elsewhere/detector.yaml", "soft: {}\n");
  const fs::path scene_file =
      dir.Write("scene.yaml", kHeader + "detector_settings: " + settings.string() + "\n");
  EXPECT_EQ(LoadScene(scene_file).detector_settings, settings.lexically_normal());
}

TEST(DetectorSettings, ReportsAMissingFileAtTheKeyWithFileAndLine) {
  TempDir dir;
  const fs::path scene_file = dir.Write("scene.yaml", kHeader + "detector_settings: nope.yaml\n");
  EXPECT_THAT(LoadErrorOf(scene_file),
              HasSubstr("scene.yaml:5: detector_settings = nope.yaml: detector settings file not "
                        "found (" +
                        (dir.path() / "nope.yaml").lexically_normal().string() + ")"));
}

TEST(DetectorSettings, IsNotCheckedWithoutTheMeshCheck) {
  TempDir dir;
  const fs::path scene_file = dir.Write("scene.yaml", kHeader + "detector_settings: nope.yaml\n");
  EXPECT_EQ(LoadErrorOf(scene_file, /*check_meshes=*/false), "");
  EXPECT_EQ(LoadScene(scene_file, LoadSceneOptions{.check_meshes = false}).detector_settings,
            (dir.path() / "nope.yaml").lexically_normal());
}

TEST(DetectorSettings, ReportsAFolderAndAValueThatIsNotAFileName) {
  TempDir dir;
  fs::create_directories(dir.path() / "folder");
  EXPECT_THAT(LoadErrorOf(dir.Write("folder.yaml", kHeader + "detector_settings: folder\n")),
              HasSubstr("folder.yaml:5: detector_settings = folder: detector settings path is not "
                        "a regular file"));
  EXPECT_THAT(LoadErrorOf(dir.Write("list.yaml", kHeader + "detector_settings: [a, b]\n")),
              HasSubstr("list.yaml:5: detector_settings = [a, b]: expected a detector settings "
                        "file name"));
}

// An included file's relative path resolves against its own folder; the including file wins.
TEST(DetectorSettings, IsInheritedThroughIncludeAndOverriddenByTheIncludingFile) {
  TempDir dir;
  const fs::path base_settings = dir.Write("base/detector.yaml", "soft: {}\n");
  const fs::path own_settings = dir.Write("own.yaml", "soft: {}\n");
  dir.Write("base/base.yaml", kHeader + "detector_settings: detector.yaml\n");
  const fs::path inheriting = dir.Write(
      "inheriting.yaml", "format: semloc-scene/1\ninclude: base/base.yaml\nname: variant\n");
  EXPECT_EQ(LoadScene(inheriting).detector_settings, base_settings.lexically_normal());
  const fs::path overriding =
      dir.Write("overriding.yaml",
                "format: semloc-scene/1\ninclude: base/base.yaml\ndetector_settings: own.yaml\n");
  EXPECT_EQ(LoadScene(overriding).detector_settings, own_settings.lexically_normal());
}

TEST(DetectorSettings, RoundTripsThroughSceneToYamlAsAnAbsolutePath) {
  TempDir dir;
  const fs::path settings = dir.Write("tuned/detector.yaml", "soft: {}\n");
  const SceneDescription scene =
      LoadScene(dir.Write("scene.yaml", kHeader + "detector_settings: tuned/detector.yaml\n"));
  const std::string text = SceneToYaml(scene);
  EXPECT_THAT(text, HasSubstr("detector_settings: " + settings.lexically_normal().string()));
  // Written elsewhere, the absolute path still names the same file.
  const SceneDescription again = LoadScene(dir.Write("copies/resolved.yaml", text));
  EXPECT_EQ(again.detector_settings, scene.detector_settings);
  EXPECT_EQ(SceneToYaml(again), text);
}

TEST(DetectorSettings, SceneToYamlLeavesTheKeyOutWhenAbsent) {
  TempDir dir;
  EXPECT_THAT(SceneToYaml(LoadScene(dir.Write("plain.yaml", kHeader))),
              Not(HasSubstr("detector_settings")));
}

}  // namespace
}  // namespace semloc::scenes
