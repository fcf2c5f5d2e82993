#include "sim/internal/atlas_resampling.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <type_traits>

#include "core/opencv_bridge.h"

namespace semloc::sim::internal {
namespace {

// IEEE half to float, for the range gradients (finite: the shader clamps them to +-1000);
// subnormal halves (below 6.1e-5 m per pixel) read as 0.
inline float HalfToFloat(std::uint16_t half) {
  const std::uint32_t sign = static_cast<std::uint32_t>(half & 0x8000u) << 16;
  const std::uint32_t magnitude = half & 0x7FFFu;
  const std::uint32_t bits =
      magnitude < 0x0400u ? sign : sign | ((magnitude << 13) + 0x38000000u);  // rebias 15->127.
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

// Largest first-order range correction kept, as a share of the range (see ResampleAtlas).
constexpr float kMaxRelativeCorrection = 0.1f;

}  // namespace

void ResampleAtlas(const ViewLayout& layout, const AtlasImages& atlas, const PanoramaCamera& camera,
                   ResampleScratch& scratch, Panorama& panorama) {
  panorama.camera = camera;
  auto fit = [&](auto& image, int channels) {
    if (image.width != camera.width || image.height != camera.height ||
        image.channels != channels ||
        image.data.size() != static_cast<size_t>(camera.width) * camera.height * channels) {
      image = std::decay_t<decltype(image)>(camera.width, camera.height, channels);
    }
  };
  fit(panorama.rgb, 3);
  fit(panorama.range, 1);
  fit(panorama.class_id, 1);
  fit(panorama.instance_id, 1);
  cv::remap(atlas.rgba, scratch.rgba, layout.bilinear_xy, layout.bilinear_fraction,
            cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat rgb = cv_bridge::AsMat(panorama.rgb);
  cv::cvtColor(scratch.rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::Mat range = cv_bridge::AsMat(panorama.range);
  cv::remap(atlas.range, range, layout.nearest_xy, cv::Mat(), cv::INTER_NEAREST);
  cv::remap(atlas.ids, scratch.ids, layout.nearest_xy, cv::Mat(), cv::INTER_NEAREST);
  // Split the ids, and move each range sample from its atlas pixel centre to the panorama
  // pixel's own ray with the range's gradient (first order): exact to well under a
  // millimetre on surfaces, whatever the views' resolution.
  const int width = camera.width;
  cv::parallel_for_(cv::Range(0, camera.height), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const auto* ids = scratch.ids.ptr<cv::Vec4w>(v);
      const auto* offsets = layout.nearest_offset.ptr<cv::Vec2f>(v);
      const size_t row = static_cast<size_t>(v) * width;
      float* ranges = panorama.range.data.data() + row;
      std::uint16_t* classes = panorama.class_id.data.data() + row;
      std::uint16_t* instances = panorama.instance_id.data.data() + row;
      for (int u = 0; u < width; ++u) {
        classes[u] = ids[u][0];
        instances[u] = ids[u][1];
        const float correction =
            offsets[u][0] * HalfToFloat(ids[u][2]) + offsets[u][1] * HalfToFloat(ids[u][3]);
        // The first-order move is kept only within a tenth of the range. Larger ones come from
        // surfaces seen almost edge-on (the range changing by a fifth of itself or more per
        // atlas pixel), where the linear model overshoots: it made ranges negative. There the
        // sample's own range, on the same surface within half an atlas pixel, is kept.
        if (std::abs(correction) <= kMaxRelativeCorrection * ranges[u]) ranges[u] += correction;
      }
    }
  });
}

}  // namespace semloc::sim::internal
