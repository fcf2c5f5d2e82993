#include "detection/internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/internal/opencv.h"

namespace semloc::detection::internal {

LevelSize PyramidLevelSize(int width_px, int height_px, double scale, int block_px) {
  LevelSize size;
  size.width_blocks =
      std::max(1, static_cast<int>(std::lround(width_px * scale / static_cast<double>(block_px))));
  size.width_px = size.width_blocks * block_px;
  size.height_px = std::max(1, static_cast<int>(std::lround(height_px * scale)));
  size.height_blocks = size.height_px / block_px;
  return size;
}

ImageF32 ResizeArea(const ImageF32& image, int width_px, int height_px) {
  if (image.width == width_px && image.height == height_px) return image;
  ImageF32 out(width_px, height_px, image.channels);
  cv::Mat view = semloc::internal::AsMat(out);
  cv::resize(semloc::internal::AsMat(image), view, cv::Size(width_px, height_px), 0, 0,
             cv::INTER_AREA);
  return out;
}

std::vector<int> PlacementColumns(int base_width_blocks, int level_width_blocks,
                                  int template_width_blocks) {
  const double ratio = static_cast<double>(level_width_blocks) / base_width_blocks;
  std::vector<int> columns(base_width_blocks);
  for (int x = 0; x < base_width_blocks; ++x) {
    const double left = (x + 0.5) * ratio - 0.5 * template_width_blocks;
    int bx = static_cast<int>(std::floor(left + 0.5)) % level_width_blocks;
    if (bx < 0) bx += level_width_blocks;
    columns[x] = bx;
  }
  return columns;
}

std::vector<int> PlacementRows(int base_height_blocks, double level_over_base_height,
                               int level_height_blocks, int template_height_blocks) {
  std::vector<int> rows(base_height_blocks);
  for (int y = 0; y < base_height_blocks; ++y) {
    const double top = (y + 0.5) * level_over_base_height - 0.5 * template_height_blocks;
    const int by = static_cast<int>(std::floor(top + 0.5));
    rows[y] = (by < 0 || by + template_height_blocks > level_height_blocks) ? -1 : by;
  }
  return rows;
}

}  // namespace semloc::detection::internal
