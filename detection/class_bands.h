#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/object_map.h"
#include "core/panorama_camera.h"
#include "detection/soft_detector.h"
#include "detection/templates.h"

namespace semloc::detection {

// Per-class elevation bands (SoftTemplate::band; beside seed 000, which takes the whole column):
// each class's 1D heatmap takes its column maxima only where the centre of one of its objects can
// appear (ElevationBandOfHeights) for its height range, from the nearest distance the pyramid
// matches at template size (the templates' cut distance times the smallest scale) to the
// visibility range, widened by margin_blocks block rows (half a block: the heatmap's rows are
// whole blocks). Clutter at other heights then does not raise a class's heatmap
// (docs/detection.md has the measurements).
struct ClassBandOptions {
  bool enabled = true;  // off: every class uses SoftDetectorOptions' band.
  // Height ranges replacing those derived from the map (ObjectMap::ClassHeights), per class name.
  std::map<std::string, ClassHeightRange> heights;
  double margin_blocks = 0.5;

  std::string Validate() const;  // "ClassBandOptions.field = value; must be ..." lines.
};

// Sets SoftTemplate::band of every template without one (matched by class name) from `heights`
// (with options.heights replacing entries) for a camera `camera_height_m` above the floor,
// templates cut template_distance_m (> 0) from their instance, the pyramid of `soft` and
// landmarks up to max_range_m; returns each template's band. With !options.enabled the templates
// are left as they are and the soft options' band is returned for those without one. Throws
// InputError for a class with no height range, or invalid arguments.
std::vector<ElevationBand> SetClassBands(std::vector<SoftTemplate>& templates,
                                         const ClassBandOptions& options,
                                         std::map<std::string, ClassHeightRange> heights,
                                         const PanoramaCamera& camera, double camera_height_m,
                                         const SoftDetectorOptions& soft,
                                         double template_distance_m, double max_range_m);

}  // namespace semloc::detection
