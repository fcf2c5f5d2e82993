#pragma once

#include <cstdint>

#include "core/image.h"

namespace semloc::recognition::internal {

// Throws InputError unless `rgb` has 3 channels and `mask` (if any) is one channel of its size.
void CheckExtractorInput(const ImageRgb8& rgb, const Image<std::uint8_t>* mask);

// Whether continuous coordinate (x, y) falls on a nonzero mask pixel.
bool OnMask(const Image<std::uint8_t>& mask, float x, float y);

}  // namespace semloc::recognition::internal
