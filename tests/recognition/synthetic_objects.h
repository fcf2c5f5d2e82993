#pragma once

// Textured test objects drawn with OpenCV, and copies of them moved by a similarity transform:
// recognition tests without a renderer.

#include <cstdint>

#include "core/image.h"
#include "recognition/learning.h"

namespace semloc::recognition::testing {

// A w x h RGB object: random coloured ellipses, rectangles and lines (from `seed`) on a grey
// card.
ImageRgb8 TexturedObject(int width, int height, std::uint64_t seed);

// `image` scaled by `scale` and rotated by `angle_deg` about its centre, on a canvas of its own
// size filled with mid grey.
ImageRgb8 Warped(const ImageRgb8& image, double scale, double angle_deg);

// `image` sheared horizontally by `shear` (x += shear * (y - centre)), same canvas.
ImageRgb8 Sheared(const ImageRgb8& image, double shear);

// A one-channel mask of `image`'s size, 255 everywhere.
Image<std::uint8_t> FullMask(const ImageRgb8& image);

// A width x height panorama of low-contrast noise (from `seed`) with `object` pasted so its
// centre column is `centre_x` (wrapping around the seam) and its centre row is height / 2.
ImageRgb8 PanoramaWith(int width, int height, const ImageRgb8& object, int centre_x,
                       std::uint64_t seed);

// A training view of the whole of `rgb` (full mask, centre in the middle).
TrainingView ViewOf(const ImageRgb8& rgb, int class_id, int view_id);

// Pastes `object` into `panorama` at centre column `centre_x` (wrapping), centre row height / 2.
void Paste(ImageRgb8& panorama, const ImageRgb8& object, int centre_x);

}  // namespace semloc::recognition::testing
