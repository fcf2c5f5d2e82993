#pragma once

#include <vector>

#include "core/bearing_heatmap.h"
#include "core/labelled_bearing.h"

namespace semloc {

// One BearingHeatmap per class 1..num_classes with `num_bins` bins: each bearing of a class
// adds a Gaussian bump of standard deviation `sigma` (radians) and height `confidence`;
// overlapping bumps combine by max so values stay in [0, 1] (seed 000 eq. 7's reason for max).
// Throws semloc::InputError if num_classes < 1, num_bins < 1, sigma <= 0, or a bearing has a
// class id outside [1, num_classes] or a non-finite bearing.
std::vector<BearingHeatmap> HeatmapsFromBearings(const LabelledBearings& bearings, int num_classes,
                                                 int num_bins, double sigma);

// The peaks of a soft heatmap as labelled bearings (how the grid localizer takes soft
// detections): bins that are circular local maxima with value >= `threshold`, at least
// `min_separation` (radians) apart (stronger peaks win), bearing refined to sub-bin precision by
// a parabola through the peak and its neighbours, confidence = peak value. Sorted by bearing.
LabelledBearings PeaksOfHeatmap(const BearingHeatmap& heatmap, double threshold,
                                double min_separation);

}  // namespace semloc
