#pragma once

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/annotations.h"
#include "core/camera_annotations.h"
#include "core/camera_image.h"
#include "core/object_map.h"
#include "core/panorama.h"
#include "core/pose2.h"

namespace semloc::sim {

// Ground truth of one rendered panorama (the annotations schema of docs/formats.md): every landmark
// of `map`, in map order, listed even when invisible, with
//  - bearing, elevation and range of its map position seen from the camera centre
//    (T_world_robot's x, y at camera_height);
//  - box and visible_pixels from panorama.instance_id (the box is the smallest circular
//    column interval holding all its pixels, so u1 < u0 when it wraps across the seam);
//  - visible_fraction = visible_pixels / unoccluded_pixels[instance id] (the pixels it would
//    cover with nothing in front, see PanoramaRenderer::UnoccludedPixels), 0 when either is 0.
// Landmarks missing from `unoccluded_pixels` count as covering nothing.
FrameAnnotations ComputeAnnotations(const ObjectMap& map, const Panorama& panorama,
                                    const Pose2& T_world_robot, double camera_height,
                                    const std::map<int, long>& unoccluded_pixels);

// Ground truth of one perspective image: every landmark of `map`, in map order, with its map
// position in the image's optical frame, the box and count of its pixels in image.instance_id
// and visible_fraction = visible / unoccluded_pixels[instance id] (0 when either is 0).
CameraAnnotations ComputeCameraAnnotations(const ObjectMap& map, const CameraImage& image,
                                           const Pose2& T_world_robot, const CameraSensor& sensor,
                                           const std::map<int, long>& unoccluded_pixels);

}  // namespace semloc::sim
