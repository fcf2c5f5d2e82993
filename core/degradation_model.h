#pragma once

#include <string>

namespace semloc {

// How a real camera on a moving robot degrades a rendered panorama's colours (seed 000 Fig. 1
// shows the motion blur of a lateral view from a moving platform). A plain value like the laser
// models: read from a scene's `degradations:` section, applied by sim::ApplyDegradations
// (sim/degradation.h), recorded with datasets. Every default is "off": the default model leaves
// an image byte for byte as it was. Seeds give no values for any of these; the shipped scenes
// set mild ones (scenes/README.md, `degradations:`).
//
// The model, in the order it is applied to each RGB channel (values in 8-bit levels, float):
//  1. lighting variation: I *= G(u, v), a smooth seeded gain field in
//     [1 - lighting_variation, 1 + lighting_variation], periodic across the seam;
//  2. motion blur during the exposure (see sim::MotionBlurShiftPx): each pixel becomes the mean
//     of the image along a line through it, of length |shift| pixels, in the direction the
//     scene moves across the sensor (horizontal wrap at the seam);
//  3. exposure: I = min(I * exposure_gain * 2^exposure_ev, 255) (the sensor saturates);
//  4. lower resolution: area-average down by downsample_factor, bilinear back up to full size
//     (periodic across the seam), so the panorama keeps its camera model;
//  5. tone curve: I = 255 * (I / 255)^gamma;
//  6. noise in output levels: I += sqrt(gaussian_sigma^2 + shot_noise_scale * I) * N(0, 1)
//     (read noise plus the Gaussian approximation of photon shot noise, variance proportional
//     to the signal as for Poisson counts with shot_noise_scale levels per photo-electron);
//  7. rounding to the nearest level, clamped to [0, 255].
struct DegradationModel {
  // Highest lighting_cycles: bounds the gain field's cost and keeps "low frequency" meaningful.
  static constexpr int kMaxLightingCycles = 64;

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
  // its highest spatial frequency (integer in [1, kMaxLightingCycles]): cycles per 360 degrees
  // horizontally and per image height vertically.
  double lighting_variation = 0.0;
  int lighting_cycles = 2;

  // Every violated constraint, one per line ("DegradationModel.gamma = 0: must be > 0"), or ""
  // if valid.
  std::string Validate() const;
  // True if the model changes nothing whatever the motion (every stage off).
  bool IsIdentity() const;
  // The exposure stage's factor, exposure_gain * 2^exposure_ev.
  double ExposureFactor() const;
};

}  // namespace semloc
