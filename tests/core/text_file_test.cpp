#include "core/text_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TextFileTestPath(const std::string& name) {
  return fs::temp_directory_path() /
         ("semloc_text_file_" + std::to_string(::getpid()) + "_" + name);
}

TEST(ReadTextFile, ReadsWhatWriteTextFileWrote) {
  const fs::path path = TextFileTestPath("round_trip.txt");
  WriteTextFile(path, std::string("a\0b\r\n", 5));
  EXPECT_EQ(ReadTextFile(path), std::string("a\0b\r\n", 5));
  fs::remove(path);
}

TEST(ReadTextFile, RefusesAFileBeyondTheLimitBeforeReadingIt) {
  // A sparse file: its size is past the limit without using the disk.
  const fs::path path = TextFileTestPath("huge.json");
  WriteTextFile(path, "{}");
  fs::resize_file(path, kMaxTextFileBytes + 1);
  try {
    ReadTextFile(path);
    FAIL() << "read a file past the limit";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("268435457 bytes: at most 256 MiB for a text file"));
  }
  fs::remove(path);
}

TEST(ReadTextFile, AMissingFileIsAnInputErrorNamingIt) {
  const fs::path path = TextFileTestPath("missing.json");
  try {
    ReadTextFile(path);
    FAIL() << "read a missing file";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
  }
}

}  // namespace
}  // namespace semloc
