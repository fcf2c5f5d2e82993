#pragma once

#include <cstdint>
#include <filesystem>

#include "core/image.h"

namespace semloc {

// Image files as used by `semloc render` and datasets. Writers produce byte-identical files
// for identical images. Writers throw std::runtime_error if the file cannot be written;
// readers throw InputError naming the path if it is missing, unreadable or of the wrong kind,
// or if its header declares an image past the limits below (checked before decoding).

// The largest image a reader decodes: 64 Mpx (a 16384 x 4096 panorama), 65,535 pixels a side.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;
inline constexpr std::uint64_t kMaxImageSide = 65535;

void WriteRgbPng(const std::filesystem::path& path, const ImageRgb8& rgb);      // 8-bit RGB PNG.
void WriteU16Png(const std::filesystem::path& path, const ImageU16& ids);       // 16-bit grey PNG.
void WriteRangeTiff(const std::filesystem::path& path, const ImageF32& range);  // float32 TIFF.

ImageRgb8 ReadRgbPng(const std::filesystem::path& path);
ImageU16 ReadU16Png(const std::filesystem::path& path);
ImageF32 ReadRangeTiff(const std::filesystem::path& path);

}  // namespace semloc
