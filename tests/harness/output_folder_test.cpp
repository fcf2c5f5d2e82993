#include "harness/internal/output_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>

namespace semloc::harness::internal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void WriteFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Names in `dir`.
std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A fresh folder per test with the output folder `out` to be inside it.
class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("semloc_output_folder_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    dir_ = root_ / "out";
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_;
  fs::path dir_;
};

TEST_F(OutputFolderTest, PublishesIntoAMissingFolder) {
  PartialFolder partial(dir_);
  WriteFile(partial.path() / "a.txt", "new");
  partial.Publish(dir_, false, "out");
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "new");
  EXPECT_EQ(Entries(root_), std::set<std::string>{"out"});
}

TEST_F(OutputFolderTest, PublishesOverAnEmptyFolder) {
  fs::create_directories(dir_);
  PartialFolder partial(dir_);
  WriteFile(partial.path() / "a.txt", "new");
  partial.Publish(dir_, false, "out");
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "new");
}

TEST_F(OutputFolderTest, LeavesAnotherWritersOutputAndDiscardsItsOwn) {
  PartialFolder first(dir_);
  WriteFile(first.path() / "a.txt", "first");
  {
    // The pid names the temporary folder, so a second writer of the same process is made by
    // hand here: another folder name, the same target.
    PartialFolder second(root_ / "other");
    WriteFile(second.path() / "a.txt", "second");
    first.Publish(dir_, false, "out");
    try {
      second.Publish(dir_, false, "out");
      FAIL() << "published over another writer's output";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("--out out: another writer completed its output there"));
    }
  }
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "first");
  EXPECT_EQ(Entries(root_), std::set<std::string>{"out"});
}

TEST_F(OutputFolderTest, ReplacesAFullFolderWholeWhenAsked) {
  fs::create_directories(dir_);
  WriteFile(dir_ / "old.txt", "old");
  PartialFolder partial(dir_);
  WriteFile(partial.path() / "a.txt", "new");
  partial.Publish(dir_, true, "out");
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"a.txt"});
  EXPECT_EQ(Entries(root_), std::set<std::string>{"out"});
}

// A run's outputs into a folder that holds a user's files too: those are kept, the run's own
// replaced (a sub-folder as a whole), the marker moved in last.
TEST_F(OutputFolderTest, MergesIntoAFolderKeepingOtherFiles) {
  fs::create_directories(dir_ / "report");
  WriteFile(dir_ / "notes.txt", "mine");
  WriteFile(dir_ / "metrics.json", "old");
  WriteFile(dir_ / "report" / "old.png", "old");
  PartialFolder partial(dir_);
  fs::create_directories(partial.path() / "report");
  WriteFile(partial.path() / "report" / "new.png", "new");
  WriteFile(partial.path() / "errors.csv", "new");
  WriteFile(partial.path() / "metrics.json", "new");
  partial.MergeInto(dir_, "metrics.json", "out");
  EXPECT_EQ(Entries(dir_),
            (std::set<std::string>{"errors.csv", "metrics.json", "notes.txt", "report"}));
  EXPECT_EQ(Entries(dir_ / "report"), std::set<std::string>{"new.png"});
  EXPECT_EQ(ReadFile(dir_ / "notes.txt"), "mine");
  EXPECT_EQ(ReadFile(dir_ / "metrics.json"), "new");
  EXPECT_EQ(Entries(root_), std::set<std::string>{"out"});
}

TEST_F(OutputFolderTest, AnUnpublishedFolderIsRemoved) {
  {
    PartialFolder partial(dir_);
    WriteFile(partial.path() / "a.txt", "new");
  }
  EXPECT_TRUE(Entries(root_).empty());
}

TEST_F(OutputFolderTest, RemovesTheFoldersOfWritersThatAreGoneButNotOfLiveOnes) {
  // Pid 1 is alive (init); the largest pid Linux hands out is below 2^22.
  fs::create_directories(root_ / "out.partial-99999999");
  fs::create_directories(root_ / "out.partial-1");
  fs::create_directories(root_ / "other.partial-99999999");
  PartialFolder partial(dir_);
  const std::set<std::string> expected = {"out.partial-1", "other.partial-99999999",
                                          partial.path().filename().string()};
  EXPECT_EQ(Entries(root_), expected);
}

}  // namespace
}  // namespace semloc::harness::internal
