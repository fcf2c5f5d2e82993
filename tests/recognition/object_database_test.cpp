#include "recognition/object_database.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace semloc::recognition {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

ObjectDatabase Small() {
  ObjectDatabase db;
  db.scene_name = "office-lab";
  db.extractor = ExtractorKind::kSift;
  db.dim = 2;
  db.class_names = {"printer", "bookshelf"};
  db.library = {1.0f, 0.0f, 0.0f, 1.0f};
  db.cfcms.push_back({2, {0, 2}, 10.0f, 20.0f, 30.0f, 2.5f, {{{1.0f, 2.0f, 3.0f, 0.5f}, 1}}});
  db.stats = {2, 1, 7, 2, 1, 0, 1};
  return db;
}

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "semloc_object_database_test";
  fs::create_directories(dir);
  return dir / name;
}

std::string ReadError(const fs::path& path) {
  try {
    ReadObjectDatabase(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ObjectDatabase, ReadsBackWhatWasWritten) {
  const fs::path path = Temp("round_trip.db");
  WriteObjectDatabase(Small(), path);
  const ObjectDatabase back = ReadObjectDatabase(path);
  EXPECT_EQ(back.scene_name, "office-lab");
  EXPECT_EQ(back.extractor, ExtractorKind::kSift);
  EXPECT_EQ(back.library, Small().library);
  ASSERT_EQ(back.cfcms.size(), 1u);
  EXPECT_EQ(back.cfcms[0].views, (std::vector<int>{0, 2}));
  EXPECT_EQ(back.cfcms[0].horizon_y, 30.0f);
  EXPECT_EQ(back.cfcms[0].parts[0].word, 1);
  EXPECT_EQ(back.cfcms[0].parts[0].pose.orientation, 0.5f);
  EXPECT_EQ(back.stats.parts_before, 7);
}

TEST(ObjectDatabase, AMissingFileIsNamed) {
  EXPECT_THAT(ReadError(Temp("nowhere.db")), HasSubstr("nowhere.db: missing"));
}

TEST(ObjectDatabase, ACorruptFileIsNamed) {
  const fs::path path = Temp("corrupt.db");
  std::ofstream(path) << "this is not a database";
  EXPECT_THAT(ReadError(path), HasSubstr("corrupt.db: not CBOR"));
  // A truncated database is refused too.
  WriteObjectDatabase(Small(), Temp("whole.db"));
  std::ifstream in(Temp("whole.db"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THAT(ReadError(path), HasSubstr("corrupt.db: "));
}

TEST(ObjectDatabase, AnotherFormatVersionIsRefused) {
  const fs::path path = Temp("version.db");
  WriteObjectDatabase(Small(), path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const size_t at = bytes.find("semloc-features/2");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 16] = '9';
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_THAT(ReadError(path), HasSubstr("version.db: format semloc-features/9: "
                                         "semloc-features/2 (re-train with semloc features "
                                         "train)"));
}

TEST(ObjectDatabase, ADatabaseOfAnotherSceneOrExtractorDoesNotFit) {
  const ObjectDatabase db = Small();
  EXPECT_NO_THROW(CheckDatabaseFits(db, "office-lab", db.class_names, std::nullopt, "x.db"));
  try {
    CheckDatabaseFits(db, "station", db.class_names, std::nullopt, "x.db");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.db: trained on scene 'office-lab': a database trained on "
                                    "scene 'station'"));
  }
  try {
    CheckDatabaseFits(db, "office-lab", db.class_names, ExtractorKind::kGrif, "x.db");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.db: extractor sift: extractor grif"));
  }
}

TEST(ObjectDatabase, ValidateNamesAWordOutsideTheLibrary) {
  ObjectDatabase db = Small();
  db.cfcms[0].parts[0].word = 5;
  EXPECT_THAT(db.Validate(), HasSubstr("ObjectDatabase.cfcms[0].parts: word 5 must be in [0, 2)"));
}

}  // namespace
}  // namespace semloc::recognition
