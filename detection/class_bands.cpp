#include "detection/class_bands.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace semloc::detection {

std::string ClassBandOptions::Validate() const {
  std::ostringstream out;
  if (!(margin_blocks >= 0.0 && std::isfinite(margin_blocks))) {
    out << "ClassBandOptions.margin_blocks = " << margin_blocks << ": must be >= 0\n";
  }
  for (const auto& [name, h] : heights) {
    if (!(h.min_centre_m <= h.max_centre_m && std::isfinite(h.min_centre_m) &&
          std::isfinite(h.max_centre_m))) {
      out << "ClassBandOptions.heights[" << name << "] = " << h.min_centre_m << ".."
          << h.max_centre_m << ": must be finite with min <= max\n";
    }
  }
  return out.str();
}

std::vector<ElevationBand> SetClassBands(std::vector<SoftTemplate>& templates,
                                         const ClassBandOptions& options,
                                         std::map<std::string, ClassHeightRange> heights,
                                         const PanoramaCamera& camera, double camera_height_m,
                                         const SoftDetectorOptions& soft,
                                         double template_distance_m, double max_range_m) {
  ThrowIfInvalid(options.Validate() + soft.Validate());
  std::vector<ElevationBand> bands;
  if (!options.enabled) {
    for (const SoftTemplate& t : templates) {
      bands.push_back(
          t.band.value_or(ElevationBand{soft.band_min_elevation, soft.band_max_elevation}));
    }
    return bands;
  }
  if (!(template_distance_m > 0.0 && max_range_m > 0.0)) {
    throw InputError(
        Problem{.key = "template distance, visibility range",
                .value = std::to_string(template_distance_m) + ", " + std::to_string(max_range_m),
                .expected = "expected distances > 0 (metres)"});
  }
  for (const auto& [name, h] : options.heights) heights[name] = h;
  const double smallest_scale = *std::min_element(soft.scales.begin(), soft.scales.end());
  const double near_m = std::min(template_distance_m * smallest_scale, max_range_m);
  // margin_blocks block rows in elevation at the horizon (where the landmarks are).
  const double y0 = camera.YOfElevation(0.0);
  const double margin = std::abs(camera.ElevationOfY(y0) -
                                 camera.ElevationOfY(y0 + options.margin_blocks * soft.block_px));
  for (SoftTemplate& t : templates) {
    if (t.band) {
      bands.push_back(*t.band);
      continue;
    }
    const auto it = heights.find(t.class_name);
    if (it == heights.end()) {
      throw InputError(Problem{.key = "class heights",
                               .value = t.class_name,
                               .expected = "expected a height range for every class"});
    }
    t.band = ElevationBandOfHeights(it->second, camera_height_m, near_m, max_range_m, margin);
    bands.push_back(*t.band);
  }
  return bands;
}

}  // namespace semloc::detection
