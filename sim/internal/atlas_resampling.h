#pragma once

// For sim/*.cpp only: the view atlas's images as read back from GL, resampled into a panorama.
// No GL here.

#include <opencv2/core.hpp>

#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "sim/internal/view_layout.h"

namespace semloc::sim::internal {

// The atlas's three targets as glReadPixels returns them (row 0 at the bottom), each of the
// atlas's size.
struct AtlasImages {
  cv::Mat rgba;   // CV_8UC4.
  cv::Mat range;  // CV_32FC1: metres along the sample's ray, +inf where nothing is hit.
  // CV_16UC4: class id, instance id, and the range's change per view pixel along x and y as
  // IEEE halves.
  cv::Mat ids;
};

// Scratch images of ResampleAtlas, reused between frames.
struct ResampleScratch {
  cv::Mat rgba, ids;
};

// Every pixel of `panorama` from the atlas of `layout` (made for `camera`): colour bilinear,
// range and ids from the nearest sample, each range moved to its panorama pixel's own ray with
// the sample's gradient. Its images are reallocated only if their size differs.
void ResampleAtlas(const ViewLayout& layout, const AtlasImages& atlas, const PanoramaCamera& camera,
                   ResampleScratch& scratch, Panorama& panorama);

}  // namespace semloc::sim::internal
