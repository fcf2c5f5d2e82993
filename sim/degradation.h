#pragma once

#include <random>
#include <string>

#include "core/degradation_model.h"
#include "core/image.h"
#include "core/panorama.h"

namespace semloc::sim {

// The robot's motion while the shutter is open, in the robot frame R (x forward, y left,
// z up); the camera is on the robot's vertical axis and the scene is static.
struct CameraMotion {
  double linear_speed = 0.0;    // m/s along motion_bearing; negative drives backwards.
  double motion_bearing = 0.0;  // radians in R, counter-clockwise from x_R; 0 for a diff drive.
  double angular_speed = 0.0;   // rad/s, yaw rate, counter-clockwise positive.
};

// Where the scene point seen at continuous column x (bearing beta of `camera`), at range
// `range_m` along the ray of row y (metres, +inf for no hit), moves across the image during
// an exposure of `exposure_time_s`: the shift in columns (positive = towards larger u).
// Its bearing changes at d(beta)/dt = v sin(beta - motion_bearing) / rho - omega, with rho the
// horizontal distance range * cos(elevation), and columns run against bearing, so the shift
// is -(width / 2 pi) * d(beta)/dt * exposure_time_s. Pure rotation blurs every column by
// omega * t * width / (2 pi); translation blurs most at right angles to the motion and not at
// all along it (the focus of expansion and its opposite) nor at infinite range. The vertical
// motion of near points (their elevation changes as the robot approaches) is left out: at
// walking speed it is well under the horizontal shift except close to the motion direction.
double MotionBlurShiftPx(const PanoramaCamera& camera, const CameraMotion& motion,
                         double exposure_time_s, double x, double y, float range_m);

// The lighting gain field of DegradationModel's step 1, width x height, one float channel,
// values in [1 - lighting_variation, 1 + lighting_variation]; all 1 when lighting_variation is
// 0. Draws its random harmonics from `rng` (nothing when lighting_variation is 0).
// Throws semloc::InputError if `model` is invalid.
ImageF32 LightingGainField(int width, int height, const DegradationModel& model,
                           std::mt19937_64& rng);

// Degrades `panorama.rgb` in place as described on DegradationModel (core/degradation_model.h);
// range, class_id and instance_id stay exact (they are ground truth). `motion` is what the robot
// did during the exposure (ignored when exposure_time_s is 0). Randomness comes from `rng` only,
// drawn in a fixed order, so the same inputs and generator state give byte-identical images; an
// identity model leaves the image untouched and draws nothing. Translation blur needs the range
// image; without one (empty) every point is taken as infinitely far. A scene's model is
// SceneDescription::degradations; a run may change any field before calling this.
// Throws semloc::InputError if `model` is invalid, or if rgb is not 3-channel of the camera's
// size or a non-empty range image has another size.
void ApplyDegradations(const DegradationModel& model, const CameraMotion& motion,
                       std::mt19937_64& rng, Panorama& panorama);

// As ApplyDegradations, on a copy.
Panorama Degraded(const Panorama& panorama, const DegradationModel& model,
                  const CameraMotion& motion, std::mt19937_64& rng);

}  // namespace semloc::sim
