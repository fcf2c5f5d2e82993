#pragma once

#include <random>
#include <string>

#include "core/image.h"
#include "core/panorama.h"
#include "scenes/scene.h"

namespace semloc::sim {

// How a real camera on a moving robot degrades a rendered panorama's colours (issue 3 item 5;
// seed 000 Fig. 1 shows the motion blur of a lateral view from a moving platform). Every
// default is "off": default options leave the image byte for byte as it was. Seeds give no
// values for any of these; the scenes set mild ones (scenes/README.md, `degradations:`).
//
// The model, in the order it is applied to each RGB channel (values in 8-bit levels, float):
//  1. lighting variation: I *= G(u, v), a smooth seeded gain field in
//     [1 - lighting_variation, 1 + lighting_variation], periodic across the seam;
//  2. motion blur during the exposure (see MotionBlurShiftPx): each pixel becomes the mean of
//     the image along a line through it, of length |shift| pixels, in the direction the scene
//     moves across the sensor (horizontal wrap at the seam);
//  3. exposure: I = min(I * exposure_gain * 2^exposure_ev, 255) (the sensor saturates);
//  4. lower resolution: area-average down by downsample_factor, bilinear back up to full size
//     (periodic across the seam), so the panorama keeps its camera model;
//  5. tone curve: I = 255 * (I / 255)^gamma;
//  6. noise in output levels: I += sqrt(gaussian_sigma^2 + shot_noise_scale * I) * N(0, 1)
//     (read noise plus the Gaussian approximation of photon shot noise, variance proportional
//     to the signal as for Poisson counts with shot_noise_scale levels per photo-electron);
//  7. rounding to the nearest level, clamped to [0, 255].
struct DegradationOptions {
  // Motion blur. The shutter stays open this long (seconds, >= 0); 0 = no motion blur.
  double exposure_time_s = 0.0;
  // Longest blur line (pixels, >= 1): bounds cost and the blur of surfaces almost touching the
  // camera, where the pinhole motion model stops being sensible anyway.
  double max_motion_blur_px = 64.0;

  // Noise, in 8-bit output levels (>= 0 each).
  double gaussian_sigma = 0.0;    // standard deviation of signal-independent read noise.
  double shot_noise_scale = 0.0;  // variance per level of signal: var = shot_noise_scale * I.

  // Exposure and tone curve.
  double exposure_gain = 1.0;  // linear factor, > 0.
  double exposure_ev = 0.0;    // stops (finite): factor 2^exposure_ev on top of the gain.
  double gamma = 1.0;          // > 0; > 1 darkens mid-tones, < 1 brightens them.

  // Lower resolution: factor >= 1 (1 = full resolution); need not be an integer.
  double downsample_factor = 1.0;

  // Lighting variation: amplitude in [0, 1) of the multiplicative gain field (0 = none), and
  // its highest spatial frequency (integer >= 1): cycles per 360 degrees horizontally and per
  // image height vertically.
  double lighting_variation = 0.0;
  int lighting_cycles = 2;

  // Every violated constraint, one per line ("DegradationOptions.gamma = 0: must be > 0"), or
  // "" if valid.
  std::string Validate() const;
  // True if the options change nothing whatever the motion (every stage off).
  bool IsIdentity() const;
};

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

// The lighting gain field of step 1, width x height, one float channel, values in
// [1 - lighting_variation, 1 + lighting_variation]; all 1 when lighting_variation is 0.
// Draws its random harmonics from `rng` (nothing when lighting_variation is 0).
// Throws semloc::InputError if options are invalid.
ImageF32 LightingGainField(int width, int height, const DegradationOptions& options,
                           std::mt19937_64& rng);

// Degrades `panorama.rgb` in place as described on DegradationOptions; range, class_id and
// instance_id stay exact (they are ground truth). `motion` is what the robot did during the
// exposure (ignored when exposure_time_s is 0). Randomness comes from `rng` only, drawn in a
// fixed order, so the same inputs and generator state give byte-identical images; identity
// options leave the image untouched and draw nothing. Translation blur needs the range image;
// without one (empty) every point is taken as infinitely far.
// Throws semloc::InputError if options are invalid, or if rgb is not 3-channel of the camera's
// size or a non-empty range image has another size.
void ApplyDegradations(const DegradationOptions& options, const CameraMotion& motion,
                       std::mt19937_64& rng, Panorama& panorama);

// As ApplyDegradations, on a copy.
Panorama Degraded(const Panorama& panorama, const DegradationOptions& options,
                  const CameraMotion& motion, std::mt19937_64& rng);

// The degradations a scene asks for (`degradations:`; all off if the scene has none). A run
// may override any field of the result before calling ApplyDegradations.
DegradationOptions DegradationOptionsOf(const scenes::SceneDescription& scene);

}  // namespace semloc::sim
