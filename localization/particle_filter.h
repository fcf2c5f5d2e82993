#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/bearing_heatmap.h"
#include "core/object_map.h"
#include "core/odometry.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"
#include "localization/grid_localizer.h"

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
  // nothing is expected are neutral. A probe (PROBES.md) found tempering by n decides whether
  // global localization in the station succeeds.
  kTempered,
};

// Which weight computation ParticleFilter::LogLikelihoods runs (both give the same numbers up
// to ~1e-5 relative; the naive one is the reference and the benchmark's baseline).
enum class LikelihoodImplementation {
  // Correlates each observed heatmap with the bump once per update; each particle then looks up
  // its predicted bearings, and renders bins only where two instances' bumps overlap.
  kFast,
  // Renders each particle's whole expected heatmap (eq. 7) and takes the inner products.
  kNaive,
};

// Options for ParticleFilter. Defaults follow seed 000 where it gives a value; where it does
// not, the comment says so.
struct ParticleFilterOptions {
  int num_particles = 10000;  // seed 000 V-B. With KLD-sampling, the maximum.
  // Eq. 7's sigma: width of an expected bump, radians, > 0 (seed 000 gives no value).
  double sigma = DegToRad(3.0);
  // Eq. 7's Phi: seed 000 IV uses 20 m; > 0. Measured from the camera centre (camera_height_m
  // up) to the landmark's map position, as the annotations' range_m: a clock 5.5 m up at 19.7 m
  // across the floor is 20.1 m away and out of range for the oracle too.
  double visibility_range_m = 20.0;
  // With a FloorPlan, an instance is also invisible when the plan blocks the line of sight
  // (beyond the paper). Visibility is tabulated per cell of `visibility_cell_m` (> 0).
  bool occlusion_aware = true;
  double visibility_cell_m = 0.5;
  // Cells within this distance (horizontal) of a landmark never block it (it stands against
  // what it hangs on); metres, >= 0. With a height-layered floor plan only the mounting needs
  // clearing, so 0.75 m is ample.
  double occlusion_end_clearance_m = 0.75;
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
  // With a FloorPlan, a particle standing in an occupied cell or off the floor loses this much
  // log-likelihood per update (>= 0): the robot cannot be inside structure.
  double occupied_log_penalty = 20.0;

  WeightModel weight_model = WeightModel::kTempered;
  double likelihood_gain = 1.0;  // kTempered: > 0 (not in the paper).
  // kTempered: >= 0; 0 switches tempering off. With 1, a pose that explains one object scores
  // as high as one that explains three; 0.5 keeps tempering (PROBES.md) but prefers more.
  double tempering_exponent = 0.5;
  double inner_product_floor = 1e-3;  // kInnerProduct: > 0.

  // Motion model eq. 5: dV ~ N(0, sigma_v^2) on each reading's speed (m/s) and
  // dOmega ~ N(0, sigma_w^2) on its turn rate (rad/s), >= 0. Seed 000 gives no values; these
  // are wider than sim's default odometry noise (0.02 m/s, 1 deg/s) so the cloud keeps its
  // diversity after resampling.
  double sigma_v = 0.1;
  double sigma_w = DegToRad(3.0);

  // Resample (low-variance) when the effective sample size falls below this fraction of the
  // particle count; in (0, 1]. 1 resamples after every update, as in seed 000.
  double resample_ess_fraction = 0.5;

  // Random-particle injection for kidnapping (beyond the paper): at each resampling, replace
  // max(injection_fraction, 1 - w_fast / w_slow) of the particles with fresh poses (augmented
  // MCL, Thrun et al., Probabilistic Robotics 8.3.5; w_slow and w_fast are running means of
  // the average likelihood with rates alpha_slow < alpha_fast). The average likelihood is
  // taken relative to that of a pose explaining the observation exactly (s = e = the
  // observed energy), so a step that shows fewer objects does not read as being lost. An
  // update whose adaptive share injects at least one particle resamples whatever the ESS (a
  // lost cloud can keep even weights). injection_fraction in [0, 1); alphas in [0, 1], both 0
  // (the default) switch the adaptive part off.
  double injection_fraction = 0.0;
  double injection_alpha_slow = 0.0;
  double injection_alpha_fast = 0.0;
  // Sensor resetting (Lenser and Veloso 2000; beyond the paper): this share, in [0, 1], of
  // the injected particles is drawn around the poses the current observation supports, the
  // rest uniformly over the free floor. Those poses are the best and runner-up modes
  // (sensor_reset_modes >= 1 of them, equally often) of a seed 001 GridLocalizer over the
  // floor (cells of sensor_reset_cell_m > 0, headings sensor_reset_heading_step in (0, pi/2],
  // association within visibility_range_m, truncated loss) run on the heatmaps' peaks
  // (PeaksOfHeatmap: >= sensor_reset_peak_threshold in (0, 1], sensor_reset_peak_separation
  // >= 0 apart), spread by N(0, sensor_reset_sigma_xy_m^2) per axis and
  // N(0, sensor_reset_sigma_yaw^2) (>= 0). Fewer than sensor_reset_min_peaks (>= 2) peaks:
  // uniform only. A 0.5 m x 2 deg grid over the 88 m x 41 m station costs ~10 ms, run only at
  // updates that inject. With the default injection (none) this does nothing.
  double sensor_reset_share = 0.8;
  double sensor_reset_cell_m = 0.5;
  double sensor_reset_heading_step = DegToRad(2.0);
  int sensor_reset_modes = 10;
  double sensor_reset_sigma_xy_m = 0.3;
  double sensor_reset_sigma_yaw = DegToRad(3.0);
  double sensor_reset_peak_threshold = 0.5;
  double sensor_reset_peak_separation = DegToRad(3.0);
  int sensor_reset_min_peaks = 3;

  // KLD-sampling (Fox 2003; beyond the paper): at resampling, draw particles until the count
  // bounds the KL divergence to the histogram posterior by kld_epsilon with probability
  // given by the normal quantile kld_z, over bins of kld_bin_xy_m x kld_bin_yaw; between
  // kld_min_particles and num_particles.
  bool kld_sampling = false;
  double kld_epsilon = 0.05;          // > 0.
  double kld_z = 2.326;               // > 0 (99 %).
  double kld_bin_xy_m = 0.5;          // > 0.
  double kld_bin_yaw = DegToRad(10);  // > 0.
  int kld_min_particles = 500;        // in [1, num_particles] (checked with kld_sampling).

  // Modes of the posterior: particle weights are binned on a grid of mode_cell_m (> 0); a mode
  // is a local maximum of the 3 x 3-cell mass holding at least min_mode_mass (in (0, 1]) of the
  // total weight, at least mode_separation_m (>= 0) from a heavier mode. Its pose is the
  // weighted mean of the particles within mode_separation_m / 2 of its cell.
  double mode_cell_m = 1.0;
  double min_mode_mass = 0.05;
  double mode_separation_m = 3.0;

  // Every violated constraint, one per line, or "" if valid, e.g.
  // "ParticleFilterOptions.num_particles = 0: must be > 0".
  std::string Validate() const;
};

// One mode of the particle posterior.
struct PoseMode {
  Pose2 pose;         // weighted mean position, circular mean heading.
  double mass = 0.0;  // fraction of the total weight, (0, 1].
  int num_particles = 0;
};

// What one update did; the harness decides what to print or plot.
struct ParticleFilterSummary {
  Pose2 estimate;               // the dominant mode's pose (or the heaviest cell's if no mode).
  int num_modes = 0;            // modes holding at least min_mode_mass.
  std::vector<PoseMode> modes;  // heaviest first.
  double effective_sample_size = 0.0;  // 1 / sum w^2 after weighting, before resampling.
  bool resampled = false;
  int num_particles = 0;     // after this update (KLD-sampling may change it).
  int num_injected = 0;      // random particles injected at this update's resampling.
  int num_sensor_reset = 0;  // of those, drawn around the observation's grid modes.
  double weight_ms = 0.0;    // wall time of the weights (eq. 6-7).
  double total_ms = 0.0;     // wall time of the whole update.
};

// The particle filter of seed 000 IV over (x, y, yaw): motion model eq. 5, weights eq. 6-7
// from per-class bearing heatmaps, low-variance resampling, and the extensions above.
// Not thread-safe; every random draw comes from the generator passed in.
class ParticleFilter {
 public:
  // Starts with num_particles poses uniform over the free floor (the FloorPlan's free cells,
  // else the bounding rectangle of the map's landmarks grown by 1 m) and uniform headings.
  // Throws semloc::InputError listing every violation of options.Validate(), of
  // map.Validate(), or "ObjectMap: no landmarks: the particle filter needs at least one".
  ParticleFilter(const ParticleFilterOptions& options, const ObjectMap& map, std::mt19937_64 rng,
                 std::optional<FloorPlan> floor_plan = std::nullopt);

  // Re-draws all particles uniformly (global localization), equal weights.
  void InitializeUniform();
  // Re-draws all particles from N(pose, diag(sigma_xy_m^2, sigma_xy_m^2, sigma_yaw^2)).
  void InitializeGaussian(const Pose2& T_world_robot, double sigma_xy_m, double sigma_yaw);

  // Prediction update (eq. 5) for one odometry reading: speed v (m/s), turn rate w (rad/s)
  // held for dt seconds, each particle with its own noise. Throws semloc::InputError on
  // non-finite values or dt < 0.
  void Predict(double v, double w, double dt);
  // Predict for every reading of `readings` after the first (see OdometrySample).
  void PredictOdometry(const std::vector<OdometrySample>& readings);

  // Perception update (eq. 6-7) and resampling. `heatmaps` holds at most one heatmap per class
  // (any subset of the map's classes; classes without one were not looked for), all with the
  // same number of bins. Throws semloc::InputError naming the heatmap if a class id is not in
  // the map, bin counts differ, a class repeats, or a value is outside [0, 1].
  ParticleFilterSummary Update(const std::vector<BearingHeatmap>& heatmaps);

  // The modes and estimate of the current weighted cloud (no update).
  ParticleFilterSummary Summarize() const;

  // Log-likelihood of every particle for `heatmaps` (validated as in Update), without changing
  // the filter. For tests and benchmarks.
  std::vector<double> LogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                                     LikelihoodImplementation implementation) const;
  // Log-likelihood of one pose (naive implementation); e.g. for a brute-force grid posterior.
  double LogLikelihoodAt(const Pose2& T_world_robot,
                         const std::vector<BearingHeatmap>& heatmaps) const;
  // Eq. 7: the heatmap a robot at `T_world_robot` expects for `class_id`, `num_bins` bins.
  BearingHeatmap ExpectedHeatmap(const Pose2& T_world_robot, int class_id, int num_bins) const;
  // Whether the instance `landmark_index` (into map().landmarks) counts as visible from
  // `position` (eq. 7's Phi, plus occlusion when enabled).
  bool IsVisible(const Eigen::Vector2d& position, int landmark_index) const;

  // Low-variance resampling of the current weights to `count` particles, equal weights after.
  // Public for tests; Update calls it when the ESS is low.
  void Resample(int count);

  std::vector<Pose2> Poses() const;
  std::vector<double> Weights() const;  // normalised, same order as Poses().
  // Replaces the cloud (e.g. for tests); weights normalised. Throws semloc::InputError if
  // sizes differ, the cloud is empty or a weight is negative or non-finite.
  void SetParticles(const std::vector<Pose2>& poses, const std::vector<double>& weights);
  int num_particles() const { return static_cast<int>(x_.size()); }
  const ParticleFilterOptions& options() const { return options_; }
  const ObjectMap& map() const { return map_; }

 private:
  struct ObservedClass;  // one heatmap prepared for lookups.
  std::vector<ObservedClass> Prepare(const std::vector<BearingHeatmap>& heatmaps) const;
  double Combine(double s, double e, int n) const;
  // Fills out[i] for every particle (the fast path, or the naive one where the fast one's
  // assumptions fail: bumps wider than a quarter turn).
  void ComputeLogLikelihoods(const std::vector<BearingHeatmap>& heatmaps,
                             const std::vector<ObservedClass>& observed, double* out) const;
  double FastLogLikelihood(double x, double y, double yaw,
                           const std::vector<ObservedClass>& observed) const;
  double NaiveLogLikelihood(double x, double y, double yaw,
                            const std::vector<BearingHeatmap>& heatmaps) const;
  // Modes and estimate from relative weights w (sum `total`).
  ParticleFilterSummary SummarizeWeights(const std::vector<double>& w, double total) const;
  // Low-variance resampling from relative weights w (sum `total`), with injection; sensor
  // resetting draws from `heatmaps` when given.
  void ResampleWeights(const std::vector<double>& w, double total, int count,
                       const std::vector<BearingHeatmap>* heatmaps);
  // The injection fraction for the next resampling (constant and adaptive parts).
  double InjectionFraction() const;
  // Appends `count` poses around the grid modes of `heatmaps`' peaks to next_*; returns how
  // many it appended (0 if the peaks are too few).
  int AppendSensorReset(const std::vector<BearingHeatmap>& heatmaps, int count);
  Eigen::Vector2d SamplePosition();
  void BuildVisibility();
  void BuildCandidates();

  ParticleFilterOptions options_;
  ObjectMap map_;
  std::mt19937_64 rng_;
  std::optional<FloorPlan> floor_plan_;
  Eigen::Vector2d sample_min_, sample_max_;
  // Landmarks by class (class_id - 1): positions and their index in map_.landmarks.
  std::vector<std::vector<int>> landmarks_of_class_;
  std::vector<double> landmark_x_, landmark_y_;
  std::vector<double> landmark_dz2_;  // (landmark z - camera height)^2.
  // Cells of visibility_cell_m over [sample_min_, sample_max_].
  int vis_cols_ = 0, vis_rows_ = 0;
  // Visibility table (occlusion): one byte per (cell, landmark).
  std::vector<unsigned char> visible_;
  // Per cell and class, the landmarks a particle in the cell may see: within range of some
  // point of the cell and not occluded from it. Cell k's class c list is
  // candidates_[candidate_start_[k * C + c] .. candidate_start_[k * C + c + 1]).
  std::vector<std::uint32_t> candidate_start_;
  std::vector<std::uint16_t> candidates_;
  // gain / max(1, n)^tempering_exponent for n = 0 .. number of landmarks (kTempered).
  std::vector<double> tempering_scale_;
  // The particles, structure of arrays, and per-update scratch (no allocation per update).
  std::vector<double> x_, y_, yaw_, log_w_;
  std::vector<double> scratch_log_likelihood_, scratch_weight_, scratch_cumulative_;
  std::vector<double> next_x_, next_y_, next_yaw_;
  mutable std::vector<int> scratch_cell_start_, scratch_order_;  // ComputeLogLikelihoods.
  double w_slow_ = 0.0, w_fast_ = 0.0;
  int last_injected_ = 0, last_sensor_reset_ = 0;
  // Sensor resetting's grid over the floor (null when injection is off or the share is 0).
  std::unique_ptr<GridLocalizer> reset_grid_;
};

}  // namespace semloc::localization
