#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/image.h"
#include "core/object_map.h"
#include "core/panorama_camera.h"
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

// The elevations at which the centre of an object of `heights` (what a detector may know of a
// class besides its exemplar: how high its objects' centres are, core/object_map.h) is seen by a
// camera `camera_height_m` above the floor from horizontal distances near_m .. far_m (0 < near_m <=
// far_m), widened by `margin` (radians, >= 0) on both sides. Seed 000 takes the whole column
// (Sec. IV); this is an option beside its equations (SoftTemplate::band, set by detect-eval and
// semloc run): the columns' maxima are taken only where the class can appear, so clutter at other
// heights (floor texture for a clock, wall posters for a trashcan) does not raise its 1D heatmap.
// Throws InputError if the arguments break these constraints.
ElevationBand ElevationBandOfHeights(const ClassHeightRange& heights, double camera_height_m,
                                     double near_m, double far_m, double margin);

// The 1D heatmap of `maps` (SoftDetector::Detect's 2D heatmap, block grid of `block_px`, level-1
// rows, value at the template centre) with column maxima taken over the rows whose centre
// elevation lies in `band`, binned as ClassHeatmaps::bearing is (ColumnsToBearingHeatmap). A band
// with no row gives an all-zero heatmap. Throws InputError if the heatmap does not fit `camera`
// and `block_px` or num_bins < 1.
BearingHeatmap BandedBearingHeatmap(const ClassHeatmaps& maps, const PanoramaCamera& camera,
                                    int block_px, const ElevationBand& band, int num_bins);

}  // namespace semloc::detection
