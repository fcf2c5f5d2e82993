#pragma once

#include <string>

#include "core/image.h"
#include "core/panorama_camera.h"

namespace semloc {

// One 360-degree panorama with per-pixel ground truth, all of camera.width x camera.height.
// Invariants: rgb has 3 channels (R, G, B); range is float32 metres along the pixel's ray from
// the camera centre, +inf where nothing was hit; class_id is 0 for "no landmark class"
// (structure, distractors, sky), else the 1-based class id of the ObjectMap; instance_id is 0
// for "not a landmark", else the landmark's instance id. Ids are exact, never blended.
struct Panorama {
  PanoramaCamera camera;
  ImageRgb8 rgb;
  ImageF32 range;
  ImageU16 class_id;
  ImageU16 instance_id;

  // "" if every channel has the camera's size and the right channel count, else what is wrong.
  std::string Validate() const;
};

}  // namespace semloc
