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

std::string ReadError(const fs::path& path, bool tiff) {
  try {
    if (tiff) {
      ReadRangeTiff(path);
    } else {
      ReadRgbPng(path);
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A 4 x 4 PNG whose IHDR is rewritten to claim 100,000 x 100,000 pixels: refused from the
// header, before OpenCV would allocate 30 GB for it.
TEST(ImageIo, RefusesAPngWhoseHeaderClaimsTooManyPixels) {
  const fs::path path = TempDir() / "huge.png";
  WriteRgbPng(path, ImageRgb8(4, 4, 3));
  std::string bytes = Slurp(path);
  for (int offset : {16, 20}) bytes.replace(offset, 4, std::string("\x00\x01\x86\xa0", 4));
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_THAT(ReadError(path, false),
              ::testing::HasSubstr("huge.png: an image of 1 to 67108864 pixels, at most 65535 a "
                                   "side; its header says 100000 x 100000"));
}

TEST(ImageIo, RefusesATiffWhoseHeaderClaimsTooManyPixels) {
  const fs::path path = TempDir() / "huge.tiff";
  WriteRangeTiff(path, ImageF32(4, 4, 1));
  std::string bytes = Slurp(path);
  ASSERT_EQ(bytes.compare(0, 4, std::string("II*\0", 4)), 0);
  const auto ifd = static_cast<std::size_t>(static_cast<unsigned char>(bytes[4]) |
                                            static_cast<unsigned char>(bytes[5]) << 8);
  const int entries = static_cast<unsigned char>(bytes[ifd]);
  for (int i = 0; i < entries; ++i) {
    const std::size_t entry = ifd + 2 + 12 * i;
    const int tag = static_cast<unsigned char>(bytes[entry]) |
                    static_cast<unsigned char>(bytes[entry + 1]) << 8;
    if (tag == 257)
      bytes.replace(entry + 2, 10, std::string("\x04\x00\x01\x00\x00\x00\x70\x11\x01\x00", 10));
  }
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_THAT(ReadError(path, true), ::testing::HasSubstr("its header says 4 x 70000"));
}

TEST(ImageIo, RefusesAFileThatIsNotAPng) {
  const fs::path path = TempDir() / "text.png";
  std::ofstream(path) << "not an image at all";
  EXPECT_THAT(ReadError(path, false),
              ::testing::HasSubstr("text.png: a PNG file (signature, then an IHDR chunk)"));
  EXPECT_THAT(ReadError(path, true), ::testing::HasSubstr("a TIFF file"));
}

}  // namespace
}  // namespace semloc
