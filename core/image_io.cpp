#include "core/image_io.h"

#include <cerrno>
#include <cstdint>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/opencv_bridge.h"

namespace semloc {
namespace {

void Write(const std::filesystem::path& path, const cv::Mat& mat, const std::vector<int>& params) {
  bool ok = false;
  errno = 0;
  try {
    ok = cv::imwrite(path.string(), mat, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw std::runtime_error(CannotWrite(path.string(), errno));
}

struct ImageSize {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
};

std::uint64_t BigEndian(const unsigned char* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
  return value;
}

std::uint64_t LittleEndian(const unsigned char* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = bytes - 1; i >= 0; --i) value = (value << 8) | p[i];
  return value;
}

// The size a PNG's IHDR chunk declares (the first chunk, at bytes 16-23), or nullopt.
std::optional<ImageSize> PngSize(const std::string& head) {
  if (head.size() < 24 || head.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      head.compare(12, 4, "IHDR") != 0) {
    return std::nullopt;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(head.data());
  return ImageSize{BigEndian(p + 16, 4), BigEndian(p + 20, 4)};
}

// The size a TIFF's first image file directory declares (tags ImageWidth 256 and ImageLength
// 257, SHORT or LONG), or nullopt.
std::optional<ImageSize> TiffSize(std::ifstream& in, const std::string& head) {
  if (head.size() < 8 ||
      (head.compare(0, 4, "II*\0", 4) != 0 && head.compare(0, 4, "MM\0*", 4) != 0)) {
    return std::nullopt;
  }
  const bool little = head[0] == 'I';
  auto number = [&](const unsigned char* p, int bytes) {
    return little ? LittleEndian(p, bytes) : BigEndian(p, bytes);
  };
  const std::uint64_t ifd = number(reinterpret_cast<const unsigned char*>(head.data()) + 4, 4);
  unsigned char count_bytes[2];
  in.clear();
  in.seekg(static_cast<std::streamoff>(ifd));
  if (!in.read(reinterpret_cast<char*>(count_bytes), 2)) return std::nullopt;
  const std::uint64_t entries = number(count_bytes, 2);
  std::optional<std::uint64_t> width, height;
  for (std::uint64_t i = 0; i < entries; ++i) {
    unsigned char entry[12];
    if (!in.read(reinterpret_cast<char*>(entry), 12)) return std::nullopt;
    const std::uint64_t tag = number(entry, 2), type = number(entry + 2, 2);
    if (tag != 256 && tag != 257) continue;
    if (type != 3 && type != 4) return std::nullopt;
    (tag == 256 ? width : height) = number(entry + 8, type == 3 ? 2 : 4);
  }
  if (!width || !height) return std::nullopt;
  return ImageSize{*width, *height};
}

// The image's size from its header, before OpenCV decodes it and allocates for it (OpenCV
// allows a gigapixel: 3 GB for an RGB image a 100-byte file can claim). Throws InputError for
// a file that is not the PNG or TIFF it should be or is larger than kMaxImagePixels.
void CheckImageHeader(const std::filesystem::path& path, bool tiff) {
  std::ifstream in(path, std::ios::binary);
  std::string head(24, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::optional<ImageSize> size = tiff ? TiffSize(in, head) : PngSize(head);
  if (!size) {
    throw InputError(Problem{.file = path.string(),
                             .expected = tiff ? "a TIFF file (byte order, 42, a directory "
                                                "giving ImageWidth and ImageLength)"
                                              : "a PNG file (signature, then an IHDR chunk)"});
  }
  if (size->width == 0 || size->height == 0 || size->width > kMaxImageSide ||
      size->height > kMaxImageSide || size->width * size->height > kMaxImagePixels) {
    throw InputError(Problem{.file = path.string(),
                             .expected = "an image of 1 to " + std::to_string(kMaxImagePixels) +
                                         " pixels, at most " + std::to_string(kMaxImageSide) +
                                         " a side; its header says " + std::to_string(size->width) +
                                         " x " + std::to_string(size->height)});
  }
}

cv::Mat Read(const std::filesystem::path& path, int flags, int expected_type,
             const char* expected) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(Problem{.file = path.string(), .expected = "file not found"});
  }
  CheckImageHeader(path, expected_type == CV_32FC1);
  cv::Mat mat = cv::imread(path.string(), flags);
  if (mat.empty()) {
    throw InputError(Problem{.file = path.string(), .expected = "unreadable image"});
  }
  if (mat.type() != expected_type) {
    throw InputError(Problem{.file = path.string(),
                             .expected = std::string("expected ") + expected + ", got " +
                                         std::to_string(mat.channels()) + " channel(s) of depth " +
                                         std::to_string(mat.depth())});
  }
  return mat;
}

// OpenCV's fast PNG setting: with no compression level given it writes zlib level 1 with
// run-length matching and one row filter (Sub) for every row. Giving any level turns on
// libpng's adaptive filtering, which tries all five filters per row and took half of the
// encoding time: on the station's degraded panorama 26 against 52 ms for 2,049 against
// 1,969 KB, on a class image 3 against 13 ms. Table: docs/formats.md.
const std::vector<int> kPngParams = {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE};

}  // namespace

void WriteRgbPng(const std::filesystem::path& path, const ImageRgb8& rgb) {
  cv::Mat bgr;
  cv::cvtColor(cv_bridge::AsMat(rgb), bgr, cv::COLOR_RGB2BGR);
  Write(path, bgr, kPngParams);
}

void WriteU16Png(const std::filesystem::path& path, const ImageU16& ids) {
  Write(path, cv_bridge::AsMat(ids), kPngParams);
}

void WriteRangeTiff(const std::filesystem::path& path, const ImageF32& range) {
  // No compression: float TIFFs must stay readable by any tool and byte-stable.
  Write(path, cv_bridge::AsMat(range), {cv::IMWRITE_TIFF_COMPRESSION, 1});
}

ImageRgb8 ReadRgbPng(const std::filesystem::path& path) {
  cv::Mat bgr = Read(path, cv::IMREAD_COLOR, CV_8UC3, "8-bit RGB");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return cv_bridge::FromMat<std::uint8_t>(rgb);
}

ImageU16 ReadU16Png(const std::filesystem::path& path) {
  return cv_bridge::FromMat<std::uint16_t>(
      Read(path, cv::IMREAD_UNCHANGED, CV_16UC1, "16-bit single-channel"));
}

ImageF32 ReadRangeTiff(const std::filesystem::path& path) {
  return cv_bridge::FromMat<float>(
      Read(path, cv::IMREAD_UNCHANGED, CV_32FC1, "float32 single-channel"));
}

}  // namespace semloc
