#include "core/image_io.h"

#include <cerrno>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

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

cv::Mat Read(const std::filesystem::path& path, int flags, int expected_type,
             const char* expected) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(Problem{.file = path.string(), .expected = "file not found"});
  }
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
