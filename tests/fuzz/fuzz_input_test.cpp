// The fuzz targets' multi-file input format and scratch folder (fuzz/fuzz_input.h).
#include "fuzz/fuzz_input.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace semloc::fuzz {
namespace {

std::optional<std::vector<InputFile>> Split(const std::string& text, const std::string& first) {
  return SplitInput(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), first);
}

TEST(FuzzInput, SplitsAtMarkersWithTheHeadAsTheFirstFile) {
  const std::string text = "head\n@@file a/b.txt\nbody a\n@@file c\n";
  const auto files = Split(text, "scene.yaml");
  ASSERT_TRUE(files);
  ASSERT_EQ(files->size(), 3u);
  EXPECT_EQ((*files)[0].name, "scene.yaml");
  EXPECT_EQ((*files)[0].bytes, "head");
  EXPECT_EQ((*files)[1].name, "a/b.txt");
  EXPECT_EQ((*files)[1].bytes, "body a");
  EXPECT_EQ((*files)[2].name, "c");
  EXPECT_EQ((*files)[2].bytes, "");
}

TEST(FuzzInput, JoinIsTheInverseOfSplit) {
  const std::string text = JoinInput({{"", "x: 1"}, {"inc.yaml", "y: 2\n"}});
  const auto files = Split(text, "scene.yaml");
  ASSERT_TRUE(files);
  ASSERT_EQ(files->size(), 2u);
  EXPECT_EQ((*files)[0].bytes, "x: 1");
  EXPECT_EQ((*files)[1].bytes, "y: 2\n");
}

TEST(FuzzInput, SkipsNamesThatLeaveTheFolderOrRepeat) {
  for (const std::string name : {"../up", "/abs", "a//b", "a/./b", "sp ace", "x\x01"}) {
    EXPECT_FALSE(Split("\n@@file " + name + "\nbody", "")) << name;
  }
  EXPECT_FALSE(Split("\n@@file a\n1\n@@file a\n2", ""));
  EXPECT_FALSE(Split("\n@@file unterminated", ""));
}

TEST(FuzzInput, ScratchFolderStartsEachInputFromTheTemplate) {
  const std::filesystem::path source =
      std::filesystem::temp_directory_path() / "semloc_fuzz_input_template.txt";
  std::ofstream(source) << "template";
  ScratchFolder scratch("test", {{source, "sub/t.txt"}});
  const std::string over = "over";
  scratch.Reset({{"sub/t.txt", over}, {"new.txt", over}});
  scratch.Reset({});
  std::ifstream in(scratch.root() / "sub/t.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "template");
  EXPECT_FALSE(std::filesystem::exists(scratch.root() / "new.txt"));
}

}  // namespace
}  // namespace semloc::fuzz
