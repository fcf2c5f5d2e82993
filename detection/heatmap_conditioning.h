#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"

namespace semloc::detection {

// How soft heatmaps are shaped before a localizer reads them as object evidence. Seed 000 feeds
// the Bhattacharyya similarities to eq. 6 as they are and is silent on their scale; these steps
// are semloc's (docs/detection.md gives the measurements behind the defaults).
enum class ContrastStretch {
  kNone,
  // clamp((z - median) / (max - median), 0, 1): the background (the similarity of clutter) reads
  // as "nothing there" and only peaks count as objects.
  kToMaximum,
  // clamp((z - median) / (threshold - median), 0, 1) with the class's hard-detector threshold as
  // the top (all zeros if it is not above the median): unlike kToMaximum, a class gets no peak
  // of 1 in a panorama where none of it is in view.
  kToThreshold,
};

// "none" | "max" | "threshold", as `semloc run --soft-stretch` takes them.
std::string ToString(ContrastStretch stretch);
// Throws InputError naming `flag` for any other text.
ContrastStretch ParseContrastStretch(const std::string& text, const std::string& flag);

struct HeatmapConditioningOptions {
  // White top-hat of this width (radians, in [0, pi); 0 = off), applied first: z - opening(z)
  // keeps peaks narrower than the width and removes plateaus wider than it. A landmark 7-20 m
  // away spans 2-8 deg; a wall seen close gives plateaus of 30-60 deg, which eq. 6 would read as
  // "an object at any of these bearings".
  double tophat_width = 0.2617993877991494;  // 15 deg.
  ContrastStretch stretch = ContrastStretch::kToMaximum;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// z - opening(z) in place over circular bins, the opening a minimum then a maximum over windows
// of `width` radians (no-op when the window is under one bin each side or wider than the
// heatmap).
void WhiteTopHat(BearingHeatmap& heatmap, double width);

// clamp((z - median) / (top - median), 0, 1) in place, top = the maximum or, if given, the
// threshold; a flat heatmap (or a threshold not above the median) becomes all zeros.
void StretchContrast(BearingHeatmap& heatmap, std::optional<double> threshold = std::nullopt);

// Applies `options` to each heatmap in place; `class_names[i]` names heatmaps[i] and picks its
// threshold from `thresholds` (else `default_threshold`) for kToThreshold. Throws InputError for
// invalid options or mismatched sizes.
void ConditionHeatmaps(std::vector<BearingHeatmap>& heatmaps,
                       const std::vector<std::string>& class_names,
                       const HeatmapConditioningOptions& options,
                       const std::map<std::string, double>& thresholds, double default_threshold);

}  // namespace semloc::detection
