#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/frame.h"
#include "core/object_map.h"
#include "scenes/scene.h"

namespace semloc::sim {

// The most steps an episode may have: its schedule and odometry are made up front, and the loop
// keeps a record per step; a million steps is 15 hours of the loop at 18 steps/s. Larger
// requests are refused by Validate.
inline constexpr int kMaxEpisodeSteps = 1'000'000;

// Options of Episode.
struct EpisodeOptions {
  // Step 1 is trajectory frame `first_frame` (>= 0). On a closed trajectory (last waypoint on
  // the first) the steps wrap around, the robot turning on the spot at the seam; otherwise
  // first_frame + num_steps (plus the kidnap jump) must not exceed the trajectory's frames.
  int first_frame = 0;
  int num_steps = 0;  // >= 0; 0 = every frame from first_frame to the trajectory's end.
  // Kidnapping: at this step (>= 2, <= the number of steps) the robot is carried
  // kidnap_jump_frames frames further along the trajectory (0: half of it) while the odometry
  // reports an ordinary step.
  std::optional<int> kidnap_step;
  int kidnap_jump_frames = 0;  // >= 0.
  // Seeds every random draw: clutter settling, odometry noise (per lap of the trajectory) and,
  // per frame, the lasers' noise and then the image degradations (core/random.h streams).
  std::uint64_t seed = 1;
  // Panorama size overrides (pixels, > 0); the scene's sensors.panorama otherwise.
  std::optional<int> width;
  std::optional<int> height;
  // Apply the scene's `degradations:` to the panoramas' colours.
  bool degrade = true;
  // Cast the scene's lasers into Frame::scans. Off, their random draws are still made, so the
  // images (degraded after the lasers) are the same either way.
  bool cast_lasers = true;
  // Count each landmark's visible fraction for the annotations (one extra render per landmark in
  // view); off, a landmark with any visible pixel has visible fraction 1.
  bool visible_fraction = true;
  // Render the scene's perspective camera (sensors.camera) into Frame::camera, with its
  // annotations (its laser depth stays empty: registration is the depth module's). Ignored when
  // the scene has no camera. The camera draws nothing random, so other outputs do not change.
  bool render_camera = false;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// One drive along a scene's trajectory in live simulation: the frames a robot would record, with
// exact ground truth, each seeded on its own (core/random.h: stream kFrame, the frame's index on
// the unwrapped trajectory), so a frame does not depend on which other frames are made. What
// `semloc dataset` writes and what the closed loop consumes; a dataset of the same scene and
// seed replays as the same frames (DatasetFrameSource).
//
// At construction: clutter is settled (sim/settling.h), the trajectory driven (sim/robot.h) and
// the odometry of every lap measured with the scene's noise (sim/odometry.h), in reading order
// from one stream per lap. Frames are rendered on demand (Next, FrameAt); the first creates the
// simulator's OpenGL context (sim::Simulator): one Episode per thread.
class Episode : public FrameSource {
 public:
  // Throws InputError for invalid options, a scene without a trajectory, or more steps than the
  // trajectory has frames (unless closed); InputError or std::runtime_error from simulation.
  Episode(const scenes::SceneDescription& scene, const EpisodeOptions& options);
  ~Episode() override;
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // FrameSource: the frames of steps 1, 2, ... in order.
  std::optional<Frame> Next() override;
  int num_frames() const override;
  const PanoramaCamera& camera() const override;
  double camera_height_m() const override;

  // The frame of step `step` (1-based, in [1, num_frames()]), in any order (for sharded
  // writers). Throws std::out_of_range for a bad step.
  Frame FrameAt(int step);

  // Replaces the options' degrade, cast_lasers and visible_fraction, e.g. once the consumers of
  // the frames are known, and starts the simulator. Throws std::logic_error after the first
  // frame was made.
  void SetOutputs(bool degrade, bool cast_lasers, bool visible_fraction);

  // The scene as simulated: clutter settled into objects and distractors.
  const scenes::SceneDescription& scene() const;
  bool settled_clutter() const;
  const ObjectMap& object_map() const;
  // The scene's lasers in Frame::scans order (laser_2d, laser_3d, tilting_laser; each if
  // configured), with the folders a dataset stores them in.
  const std::vector<DatasetLaser>& lasers() const;
  // Frames of one pass along the trajectory.
  int trajectory_frames() const;
  // Time and true pose of every step, on the episode's clock (the trajectory's, continued over
  // laps; a kidnapping takes no time).
  std::vector<StampedPose> GroundTruth() const;
  // The measured odometry from step 1's frame to the last step's: the readings every frame's
  // Frame::odometry draws from, without repeats. Without kidnapping or wrap-around, and from
  // frame 0, every reading of the path up to the last frame.
  std::vector<OdometrySample> OdometryLog() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace semloc::sim
