#include "core/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace semloc {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("semloc_image_io_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ImageIo, RgbPngRoundTripsExactlyAndIsByteStable) {
  ImageRgb8 rgb(37, 11, 3);
  for (size_t i = 0; i < rgb.data.size(); ++i) rgb.data[i] = static_cast<std::uint8_t>(i * 7);
  const fs::path dir = TempDir();
  WriteRgbPng(dir / "a.png", rgb);
  WriteRgbPng(dir / "b.png", rgb);
  EXPECT_EQ(ReadRgbPng(dir / "a.png"), rgb);
  EXPECT_EQ(Slurp(dir / "a.png"), Slurp(dir / "b.png"));
}

TEST(ImageIo, U16PngKeepsFullRange) {
  ImageU16 ids(5, 4, 1);
  ids.at(0, 0) = 65535;
  ids.at(4, 3) = 1234;
  const fs::path dir = TempDir();
  WriteU16Png(dir / "ids.png", ids);
  EXPECT_EQ(ReadU16Png(dir / "ids.png"), ids);
}

TEST(ImageIo, RangeTiffKeepsFloatsAndInfinity) {
  ImageF32 range(6, 3, 1, std::numeric_limits<float>::infinity());
  range.at(1, 1) = 3.14159f;
  range.at(5, 2) = 0.001f;
  const fs::path dir = TempDir();
  WriteRangeTiff(dir / "r.tiff", range);
  const ImageF32 back = ReadRangeTiff(dir / "r.tiff");
  EXPECT_EQ(back.data, range.data);
  EXPECT_TRUE(std::isinf(back.at(0, 0)));
}

TEST(ImageIo, ReadingAMissingFileNamesIt) {
  try {
    ReadRgbPng("/nonexistent/rgb.png");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/rgb.png: file not found"));
  }
}

TEST(ImageIo, ReadingTheWrongKindOfImageSaysWhatWasExpected) {
  ImageRgb8 rgb(4, 4, 3);
  const fs::path dir = TempDir();
  WriteRgbPng(dir / "rgb.png", rgb);
  EXPECT_THROW(ReadU16Png(dir / "rgb.png"), InputError);
}

}  // namespace
}  // namespace semloc
