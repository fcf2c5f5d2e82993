#include "apps/cli.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/annotations.h"
#include "core/image_io.h"
#include "tests/support/run_cli.h"

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = ::semloc::test_support::CliResult;
using ::semloc::test_support::RunSemloc;

const std::string kSource = SEMLOC_SOURCE_DIR;
const std::string kStation = kSource + "/scenes/station.yaml";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("semloc_cli_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(Cli, HelpOnEverySubcommandExitsZero) {
  for (const char* sub : {"validate", "render"}) {
    const Result r = RunSemloc({sub, "--help"});
    EXPECT_EQ(r.status, kExitOk) << sub;
    EXPECT_THAT(r.out, HasSubstr("SCENE")) << sub;
  }
}

TEST(Cli, MissingSubcommandIsAUsageError) {
  EXPECT_EQ(RunSemloc({}).status, kExitBadInput);
  EXPECT_EQ(RunSemloc({"frobnicate"}).status, kExitBadInput);
}

TEST(Cli, UnknownFlagIsAUsageError) {
  const Result r = RunSemloc({"render", kStation, "--out", "/tmp/x", "--colour", "red"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--colour"));
}

TEST(Cli, ValidateMissingSceneNamesTheFile) {
  const Result r = RunSemloc({"validate", "/nonexistent/scene.yaml"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/scene.yaml"));
}

TEST(Cli, ValidatesTheShippedScenes) {
  for (const char* name : {"station.yaml", "office.yaml"}) {
    const std::string path = kSource + "/scenes/" + name;
    if (!fs::exists(path)) GTEST_SKIP() << path << " not there yet";
    const Result r = RunSemloc({"validate", path});
    EXPECT_EQ(r.status, kExitOk) << r.err;
    EXPECT_THAT(r.out, HasSubstr("valid semloc-scene/1 scene"));
  }
}

TEST(Cli, RenderRejectsMalformedPoseNamingTheFlag) {
  if (!fs::exists(kStation)) GTEST_SKIP() << "station not there yet";
  const Result r = RunSemloc({"render", kStation, "--pose", "10,nan,0", "--out", "/tmp/x"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--pose = 10,nan,0: expected X,Y,YAW_DEG"));
}

TEST(Cli, RenderRejectsPoseOffTheFloor) {
  if (!fs::exists(kStation)) GTEST_SKIP() << "station not there yet";
  const Result r = RunSemloc({"render", kStation, "--pose", "500,20,0", "--out", "/tmp/x"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--pose = 500,20,0: expected a position on the floor"));
}

TEST(Cli, RenderRejectsZeroWidth) {
  if (!fs::exists(kStation)) GTEST_SKIP() << "station not there yet";
  const Result r = RunSemloc({"render", kStation, "--width", "0", "--out", "/tmp/x"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--width"));
}

TEST(Cli, RenderWritesTheFiveFilesWithConsistentSizes) {
  if (!fs::exists(kStation)) GTEST_SKIP() << "station not there yet";
  const fs::path dir = TempDir("render");
  const Result r =
      RunSemloc({"render", kStation, "--width", "512", "--height", "128", "--out", dir.string()});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const ImageRgb8 rgb = ReadRgbPng(dir / "rgb.png");
  const ImageF32 range = ReadRangeTiff(dir / "range.tiff");
  const ImageU16 cls = ReadU16Png(dir / "class.png");
  const ImageU16 inst = ReadU16Png(dir / "instance.png");
  EXPECT_EQ(rgb.width, 512);
  EXPECT_EQ(rgb.height, 128);
  EXPECT_EQ(range.width, 512);
  EXPECT_EQ(cls.height, 128);
  EXPECT_EQ(inst.width, 512);
  std::ifstream in(dir / "annotations.json");
  std::stringstream text;
  text << in.rdbuf();
  const FrameAnnotations a = AnnotationsFromJson(text.str(), "annotations.json");
  EXPECT_EQ(a.camera.width, 512);
  EXPECT_GE(a.landmarks.size(), 17u);  // 4 clocks, 8 trashcans, 3 payphones, 2 groups.
  // Every pixel of a visible landmark's instance lies on a landmark class.
  int mismatched = 0;
  for (size_t i = 0; i < inst.data.size(); ++i)
    mismatched += (inst.data[i] != 0) != (cls.data[i] != 0);
  EXPECT_EQ(mismatched, 0);
}

TEST(Cli, DetectEvalRejectsAMissingThresholdFileNamingIt) {
  const Result r = RunSemloc({"detect-eval", kStation, "--hard-thresholds", "/nonexistent/t.csv"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/t.csv"));
}

// One frame: the thresholds chosen on it are written, and read back by --hard-thresholds.
TEST(Cli, DetectEvalSelectsThresholdsAndLoadsThemBack) {
  const fs::path dir = TempDir("detect_eval_thresholds");
  const Result chosen = RunSemloc({"detect-eval", kStation, "--frames", "1", "--first-frame", "1",
                                   "--select-thresholds", "--out", dir.string()});
  ASSERT_EQ(chosen.status, kExitOk) << chosen.err;
  EXPECT_THAT(chosen.out, HasSubstr("class,threshold,f1"));
  const fs::path csv = dir / "hard_thresholds.csv";
  ASSERT_TRUE(fs::exists(csv));
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "class,threshold,f1,true_positives,false_negatives,false_positives");
  const Result loaded = RunSemloc({"detect-eval", kStation, "--frames", "1", "--detector", "hard",
                                   "--hard-thresholds", csv.string()});
  EXPECT_EQ(loaded.status, kExitOk) << loaded.err;
  EXPECT_THAT(loaded.out, HasSubstr("hard,clock,"));
  fs::remove_all(dir);
}

TEST(Cli, RunRejectsAnUnknownSoftStretchOrANegativeTopHat) {
  const Result stretch = RunSemloc({"run", kStation, "--soft-stretch", "median"});
  EXPECT_EQ(stretch.status, kExitBadInput);
  EXPECT_THAT(stretch.err, HasSubstr("--soft-stretch"));
  const Result tophat = RunSemloc({"run", kStation, "--soft-tophat", "-3"});
  EXPECT_EQ(tophat.status, kExitBadInput);
  EXPECT_THAT(tophat.err, HasSubstr("--soft-tophat"));
}

}  // namespace
}  // namespace semloc::cli
