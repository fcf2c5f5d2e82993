#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "detection/soft_detector.h"

namespace semloc::detection {

// Reads a template image (PNG, JPEG, ...; e.g. a crop of a real photograph). An alpha channel
// is dropped. Throws InputError naming the path if the file is missing or unreadable, or is not an
// 8-bit colour image (grey-scale and 16-bit images are rejected, not converted, so that a
// template is matched in the colours it was made in).
ImageRgb8 ReadTemplateImage(const std::filesystem::path& path);

// The mask of a template image with an alpha channel (non-zero alpha = object), or an empty
// image if it has none. Throws as ReadTemplateImage.
ImageRgb8 ReadTemplateMask(const std::filesystem::path& path);

// Writes `t.image` as an 8-bit PNG, with `t.mask` (if any) as its alpha channel, so that
// ReadTemplates gives the template back. Throws std::runtime_error if it cannot be written.
void WriteTemplateImage(const std::filesystem::path& path, const SoftTemplate& t);

// One template per class from `dir`/<class name>.png, class ids 1..N in the order given, masked
// by the alpha channel where there is one.
// Throws InputError listing every missing or unusable file.
std::vector<SoftTemplate> ReadTemplates(const std::filesystem::path& dir,
                                        const std::vector<std::string>& class_names);

}  // namespace semloc::detection
