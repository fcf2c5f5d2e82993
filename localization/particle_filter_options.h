#pragma once

#include <string>

#include "core/angles.h"

namespace semloc::localization {

// How a particle's weight follows from the observed and expected heatmaps (seed 000 eq. 6-7).
// Both use s = sum over observed classes j of <z_j, zhat_j> / E and e = sum_j |zhat_j|^2 / E,
// where E is the energy sum_b g(b)^2 of one expected bump, so s counts matched objects and e
// counts expected ones (exactly, for bumps that do not overlap).
enum class WeightModel {
  // Seed 000 eq. 6 as printed: likelihood = inner_product_floor + s. The floor keeps a particle
  // that expects nothing (or sees nothing) alive; the paper is silent on that case.
  kInnerProduct,
  // Gaussian residual of the heatmaps, log-likelihood = gain * (2 s - e), tempered by the
  // number n of objects the particle expects: divided by max(1, n)^tempering_exponent.
  // Matched objects raise the weight, expected-but-unseen ones lower it, observations where
  // nothing is expected are neutral.
  kTempered,
};

// Each options struct's Validate(prefix) returns every violated constraint, one per line, each
// named `prefix`.`field`, or "" if valid. Defaults follow seed 000 where it gives a value; where
// it does not, the comment says so. Defaults and their history: docs/localization.md.

// Motion model eq. 5: dV ~ N(0, sigma_v_mps^2) on each odometry reading's speed and
// dOmega ~ N(0, sigma_w_radps^2) on its turn rate; both >= 0. Seed 000 gives no values; these
// are wider than sim's default odometry noise (0.02 m/s, 1 deg/s) so the cloud keeps its
// diversity after resampling.
// compose_readings: PredictOdometry applies a frame's readings at once, drawing each
// particle's displacement from the Gaussian that eq. 5's per-reading noise gives to first order
// (its covariance propagated reading by reading, the same for every particle in its own frame):
// three normals per particle per frame instead of two per reading. The neglected terms are of
// the order of the heading noise squared (1e-4 rad^2 over a second at these sigmas). false:
// eq. 5 once per reading, as seed 000 writes it.
struct MotionNoiseOptions {
  double sigma_v_mps = 0.1;
  double sigma_w_radps = DegToRad(3.0);
  bool compose_readings = true;

  std::string Validate(const std::string& prefix = "MotionNoiseOptions") const;
};

// The weights (eq. 6-7).
struct LikelihoodOptions {
  // Eq. 7's sigma: width of an expected bump, radians, > 0 (seed 000 gives no value).
  double sigma = DegToRad(3.0);
  WeightModel weight_model = WeightModel::kTempered;
  double gain = 1.0;  // kTempered: > 0 (not in the paper).
  // kTempered: >= 0; 0 switches tempering off. With 1, a pose that explains one object scores
  // as high as one that explains three; 0.5 keeps tempering but prefers more.
  double tempering_exponent = 0.5;
  double inner_product_floor = 1e-3;  // kInnerProduct: > 0.
  // With a FloorPlan, a particle standing in an occupied cell or off the floor loses this much
  // log-likelihood per update (>= 0): the robot cannot be inside structure.
  double occupied_log_penalty = 20.0;

  std::string Validate(const std::string& prefix = "LikelihoodOptions") const;
};

// Which landmarks a pose sees (eq. 7's Phi, plus occlusion beyond the paper).
struct VisibilityOptions {
  // Eq. 7's Phi: seed 000 IV uses 20 m; > 0. Measured from the camera centre (camera_height_m
  // up) to the landmark's map position, as the annotations' range_m: a clock 5.5 m up at 19.7 m
  // across the floor is 20.1 m away and out of range for the oracle too.
  double range_m = 20.0;
  // With a FloorPlan, an instance is also invisible when the plan blocks the line of sight.
  // Visibility is tabulated per cell of `cell_m` (> 0).
  bool occlusion_aware = true;
  double cell_m = 0.5;
  // Cells within this distance (horizontal) of a landmark never block it (it stands against
  // what it hangs on); metres, >= 0. With a height-layered floor plan only the mounting needs
  // clearing, so 0.75 m is ample.
  double end_clearance_m = 0.75;
  // With a height-layered floor plan (FloorPlan::has_occluder_layers), sight runs in 3D from
  // the camera, camera_height_m above the floor (> 0; the harness passes the scene's), to a
  // point landmark_sight_height_m above the landmark's map position (finite): a clock high on
  // a pilaster shows over the pilaster's base and a booth's walls, a trashcan behind them does
  // not. 0.45 m is mid-height of the station's floor-standing landmarks (0.9 m trashcans) and
  // within the 0.5 m radius of a clock's dial, whose map position is its centre. When the map
  // has its classes' vertical extents (ObjectMap::class_extents), a landmark instead counts as
  // visible if any of three points at a quarter, half and nine tenths of its height is: a 2.4 m
  // payphone shows over a pilaster's 1.5 m base that hides a trashcan.
  double camera_height_m = 1.6;
  double landmark_sight_height_m = 0.45;

  std::string Validate(const std::string& prefix = "VisibilityOptions") const;
};

// Resample (low-variance) when the effective sample size falls below `ess_fraction` of the
// particle count; in (0, 1]. 1 resamples after every update, as in seed 000.
struct ResamplingOptions {
  double ess_fraction = 0.5;

  std::string Validate(const std::string& prefix = "ResamplingOptions") const;
};

// Random-particle injection for kidnapping (beyond the paper): at each resampling, replace
// max(fraction, 1 - w_fast / w_slow) of the particles with fresh poses (augmented MCL, Thrun et
// al., Probabilistic Robotics 8.3.5; w_slow and w_fast are running means of the average
// likelihood with rates alpha_slow < alpha_fast). The average likelihood is taken relative to
// that of a pose explaining the observation exactly (s = e = the observed energy), so a step
// that shows fewer objects does not read as being lost. An update whose adaptive share injects
// at least one particle resamples whatever the ESS (a lost cloud can keep even weights).
// fraction in [0, 1); alphas in [0, 1], both 0 (the default) switch the adaptive part off.
struct InjectionOptions {
  double fraction = 0.0;
  double alpha_slow = 0.0;
  double alpha_fast = 0.0;

  // Whether any particles are ever injected.
  bool enabled() const { return fraction > 0.0 || alpha_slow > 0.0; }
  std::string Validate(const std::string& prefix = "InjectionOptions") const;
};

// Sensor resetting (Lenser and Veloso 2000; beyond the paper): this share, in [0, 1], of the
// injected particles is drawn around the poses the current observation supports, the rest
// uniformly over the free floor. Those poses are the best and runner-up modes (num_modes >= 1
// of them, equally often) of a seed 001 GridLocalizer over the floor (cells of cell_m > 0,
// headings heading_step in (0, pi/2], association within the visibility range, truncated loss)
// run on the heatmaps' peaks (PeaksOfHeatmap: >= peak_threshold in (0, 1], peak_separation
// >= 0 apart), spread by N(0, sigma_xy_m^2) per axis and N(0, sigma_yaw^2) (>= 0). Fewer than
// min_peaks (>= 2) peaks: uniform only. The grid runs only at updates that inject, so with the
// default injection (none) this does nothing.
// initial_share, in [0, 1): at the first update after a uniform (re)initialization, this share
// of the cloud is re-drawn the same way around the first observation's grid modes before it is
// weighted, so global localization starts at the poses that panorama supports, its aliases
// included (0: off; independent of the injection).
// initial_modes: where the initial reset's modes come from (the injection's always come from
// the seed 001 grid).
enum class ResetModes {
  // Seed 001's grid localizer on the heatmaps' peaks, as for the injection.
  kGridLocalizer,
  // The filter's own weights (eq. 6-7) on the same grid of cells and headings, the num_modes
  // best separation_m apart: unlike seed 001's cost, they penalise landmarks a pose expects but
  // the observation lacks.
  kLikelihood,
};

// "grid" or "likelihood"; throws semloc::InputError naming `key` otherwise.
ResetModes ParseResetModes(const std::string& text, const std::string& key);

struct SensorResetOptions {
  double share = 0.8;
  double initial_share = 0.0;
  ResetModes initial_modes = ResetModes::kGridLocalizer;
  double cell_m = 0.5;
  double heading_step = DegToRad(2.0);
  int num_modes = 10;
  double separation_m = 1.0;  // >= 0: the modes' least distance apart (the grid's runner-ups).
  double sigma_xy_m = 0.3;
  double sigma_yaw = DegToRad(3.0);
  double peak_threshold = 0.5;
  double peak_separation = DegToRad(3.0);
  int min_peaks = 3;

  std::string Validate(const std::string& prefix = "SensorResetOptions") const;
};

// KLD-sampling (Fox 2003; beyond the paper): at resampling, draw particles until the count
// bounds the KL divergence to the histogram posterior by `epsilon` with probability given by
// the normal quantile `z`, over bins of bin_xy_m x bin_yaw; between min_particles and
// ParticleFilterOptions::num_particles.
struct KldSamplingOptions {
  bool enabled = false;
  double epsilon = 0.05;          // > 0.
  double z = 2.326;               // > 0 (99 %).
  double bin_xy_m = 0.5;          // > 0.
  double bin_yaw = DegToRad(10);  // > 0.
  // >= 1, checked when enabled; ParticleFilterOptions::Validate also checks <= num_particles.
  int min_particles = 500;

  std::string Validate(const std::string& prefix = "KldSamplingOptions") const;
};

// Modes of the posterior: particle weights are binned on a grid of cell_m (> 0); a mode is a
// local maximum of the 3 x 3-cell mass holding at least min_mass (in (0, 1]) of the total
// weight, at least separation_m (>= 0) from a heavier mode. Its pose is the weighted mean of the
// particles within separation_m / 2 of its cell.
struct PoseModeOptions {
  double cell_m = 1.0;
  double min_mass = 0.05;
  double separation_m = 3.0;

  std::string Validate(const std::string& prefix = "PoseModeOptions") const;
};

// The most particles a filter may have (num_particles, initial_particles): about 150 bytes each
// in the loop, so 1.5 GB. Larger requests are refused by Validate before anything is allocated.
inline constexpr int kMaxParticles = 10'000'000;

// Options for ParticleFilter.
struct ParticleFilterOptions {
  int num_particles = 10000;  // seed 000 V-B; > 0. With KLD-sampling, the maximum.
  // Global localization's cloud (beyond the paper): a uniform (re)initialization draws this
  // many particles, which the first update weights and resamples down to num_particles, so the
  // first observation is integrated over a denser cover of the floor (10,000 particles over the
  // station's 3,600 m2 and 360 degrees leave about one within 1 m and 10 degrees of any pose).
  // 0: num_particles; otherwise >= num_particles.
  int initial_particles = 0;
  MotionNoiseOptions motion;
  LikelihoodOptions likelihood;
  VisibilityOptions visibility;
  ResamplingOptions resampling;
  InjectionOptions injection;
  SensorResetOptions sensor_reset;
  KldSamplingOptions kld;
  PoseModeOptions modes;

  // Every violated constraint of every part, one per line, or "" if valid, e.g.
  // "ParticleFilterOptions.injection.fraction = -1: must be in [0, 1)".
  std::string Validate() const;
};

}  // namespace semloc::localization
