#include "detection/templates.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/internal/opencv.h"

namespace semloc::detection {

ImageRgb8 ReadTemplateImage(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(Problem{.file = path.string(), .expected = "template image not found"});
  }
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    throw InputError(Problem{.file = path.string(),
                             .expected = "cannot decode the file as an image (PNG, JPEG, ...)"});
  }
  const char* depth_names[] = {"8-bit",          "8-bit signed", "16-bit",       "16-bit signed",
                               "32-bit integer", "32-bit float", "64-bit float", "16-bit float"};
  if (image.depth() != CV_8U) {
    throw InputError(Problem{.file = path.string(),
                             .value = std::string(depth_names[image.depth()]) + " image",
                             .expected = "expected an 8-bit RGB template"});
  }
  if (image.channels() != 3 && image.channels() != 4) {
    throw InputError(
        Problem{.file = path.string(),
                .value = std::to_string(image.channels()) + "-channel (grey-scale) image",
                .expected = "expected an 8-bit RGB template"});
  }
  cv::Mat rgb;
  cv::cvtColor(image, rgb, image.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
  return semloc::internal::FromMat<std::uint8_t>(rgb);
}

ImageRgb8 ReadTemplateMask(const std::filesystem::path& path) {
  ReadTemplateImage(path);  // the same checks and messages.
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.channels() != 4) return {};
  cv::Mat alpha;
  cv::extractChannel(image, alpha, 3);
  return semloc::internal::FromMat<std::uint8_t>(alpha);
}

void WriteTemplateImage(const std::filesystem::path& path, const SoftTemplate& t) {
  cv::Mat bgr;
  cv::cvtColor(semloc::internal::AsMat(t.image), bgr, cv::COLOR_RGB2BGR);
  if (!t.mask.empty()) {
    cv::Mat bgra;
    std::vector<cv::Mat> planes;
    cv::split(bgr, planes);
    planes.push_back(semloc::internal::AsMat(t.mask).clone());
    cv::merge(planes, bgra);
    bgr = bgra;
  }
  if (!cv::imwrite(path.string(), bgr)) throw std::runtime_error("cannot write " + path.string());
}

std::vector<SoftTemplate> ReadTemplates(const std::filesystem::path& dir,
                                        const std::vector<std::string>& class_names) {
  std::vector<SoftTemplate> templates;
  std::vector<Problem> problems;
  for (size_t i = 0; i < class_names.size(); ++i) {
    try {
      const std::filesystem::path path = dir / (class_names[i] + ".png");
      templates.push_back({class_names[i], static_cast<int>(i) + 1, ReadTemplateImage(path),
                           ReadTemplateMask(path)});
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return templates;
}

}  // namespace semloc::detection
