#pragma once

// For core/*.cpp only: the shape checks the image bundles' Validate() share.

#include <sstream>

#include "core/image.h"

namespace semloc::internal {

// Appends "<type>.<name> is WxHxC: expected ..." to `out` unless `image` is width x height with
// `channels` channels and matching storage.
template <typename T>
void CheckImageShape(const Image<T>& image, const char* type, const char* name, int width,
                     int height, int channels, std::ostringstream& out) {
  if (image.width != width || image.height != height || image.channels != channels ||
      image.data.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    out << type << "." << name << " is " << image.width << "x" << image.height << "x"
        << image.channels << ": expected " << width << "x" << height << "x" << channels << "\n";
  }
}

}  // namespace semloc::internal
