// `semloc locate` and `semloc features` refuse bad databases and flags before rendering.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/cli.h"
#include "recognition/object_database.h"
#include "tests/support/run_cli.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;
using test_support::RunSemloc;
using ::testing::HasSubstr;

const std::string kOffice = std::string(SEMLOC_SOURCE_DIR) + "/scenes/office.yaml";

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "semloc_features_bad_input";
  fs::create_directories(dir);
  return dir / name;
}

// A valid database of another scene (or of the office, with `scene` "office-lab").
fs::path WriteDatabase(const std::string& name, const std::string& scene,
                       const std::vector<std::string>& classes) {
  recognition::ObjectDatabase db;
  db.scene_name = scene;
  db.extractor = recognition::ExtractorKind::kSift;
  db.dim = 2;
  db.class_names = classes;
  db.library = {1.0f, 0.0f};
  db.cfcms.push_back({1, {0}, 0.0f, 0.0f, 0.0f, 1.0f, {{{1.0f, 1.0f, 2.0f, 0.0f}, 0}}});
  const fs::path path = Temp(name);
  recognition::WriteObjectDatabase(db, path);
  return path;
}

TEST(LocateBadInput, AMissingDatabaseExitsTwoNamingIt) {
  const auto r = RunSemloc({"locate", kOffice, "--pose", "5,5,0", "--db", "/nowhere/x.db"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("/nowhere/x.db: missing"));
}

TEST(LocateBadInput, ACorruptDatabaseExitsTwoNamingIt) {
  const fs::path path = Temp("corrupt.db");
  std::ofstream(path) << "not a database";
  const auto r = RunSemloc({"locate", kOffice, "--pose", "5,5,0", "--db", path.string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("corrupt.db: not CBOR"));
}

TEST(LocateBadInput, ADatabaseOfAnotherSceneExitsTwoNamingIt) {
  const fs::path path = WriteDatabase("station.db", "station-main-hall", {"clock"});
  const auto r = RunSemloc({"locate", kOffice, "--pose", "5,5,0", "--db", path.string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("station.db: trained on scene 'station-main-hall': a database "
                               "trained on scene 'office-lab'"));
}

TEST(LocateBadInput, ADatabaseOfAnotherFormatVersionExitsTwoNamingIt) {
  const fs::path path = WriteDatabase("old.db", "station", {"clock"});
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  bytes[bytes.find("semloc-features/2") + 16] = '0';
  std::ofstream(path, std::ios::binary) << bytes;
  const auto r = RunSemloc({"locate", kOffice, "--pose", "5,5,0", "--db", path.string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("old.db: format semloc-features/0"));
}

TEST(LocateBadInput, EveryBadFlagAtOnce) {
  const auto r = RunSemloc(
      {"locate", kOffice, "--pose", "5,five,0", "--detector", "sonar", "--extractor", "surf"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--pose = 5,five,0"));
  EXPECT_THAT(r.err, HasSubstr("--detector = sonar: must be features or oracle"));
  EXPECT_THAT(r.err, HasSubstr("--extractor = surf: grif or sift"));
}

TEST(LocateBadInput, APoseOffTheFloorExitsTwo) {
  const auto r = RunSemloc({"locate", kOffice, "--pose", "50,5,0", "--detector", "oracle"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--pose = 50,5: a position on the floor of office-lab"));
}

TEST(FeaturesBadInput, TrainWithAnUnknownExtractorExitsTwo) {
  const auto r = RunSemloc(
      {"features", "train", kOffice, "--out", Temp("x.db").string(), "--extractor", "orb"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--extractor = orb: grif or sift"));
}

TEST(FeaturesBadInput, EvalWithABrokenTestPathExitsTwoNamingTheLine) {
  const fs::path path = Temp("path.csv");
  std::ofstream(path) << "x,y,yaw_deg\n1,2,3\n4,five,6\n";
  const fs::path db = WriteDatabase("office.db", "office-lab", {"bookshelf"});
  const auto r = RunSemloc({"features", "eval", kOffice, "--db", db.string(), "--path",
                            path.string(), "--out", Temp("eval").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("path.csv:3: 4,five,6: three finite numbers x,y,yaw_deg"));
}

TEST(FeaturesBadInput, EvalNamesBadAngleFlagsInDegrees) {
  const auto r = RunSemloc({"features", "eval", kOffice, "--out", Temp("eval").string(),
                            "--max-tilt-deg", "200", "--truncation-deg", "0"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--max-tilt-deg = 200: an angle in [0, 180] (degrees)"));
  EXPECT_THAT(r.err, HasSubstr("--truncation-deg = 0: an angle in (0, 180] (degrees)"));
}

TEST(FeaturesBadInput, EvalNamesABadRangeToleranceAndHorizonError) {
  const auto r = RunSemloc({"features", "eval", kOffice, "--out", Temp("eval").string(),
                            "--range-tolerance", "-1", "--max-horizon-error-px", "-2"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--range-tolerance = -1: must be > 0 (infinity: ignore)"));
  EXPECT_THAT(r.err, HasSubstr("--max-horizon-error-px = -2: must be >= 0 (pixels)"));
}

}  // namespace
}  // namespace semloc
