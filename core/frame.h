#pragma once

#include <optional>
#include <vector>

#include "core/annotations.h"
#include "core/camera_annotations.h"
#include "core/camera_image.h"
#include "core/laser_scan.h"
#include "core/odometry.h"
#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "core/pose2.h"

namespace semloc {

// One image of the perspective camera (the scene's sensors.camera) with its ground truth.
struct CameraFrame {
  CameraImage image;
  CameraAnnotations annotations;
  // The tilting laser's sweep from this frame registered into the image (depth/registration.h):
  // z-depth in metres at the pixels a point landed on, NaN elsewhere; empty when the source has
  // no tilting laser or did not register it.
  ImageF32 laser_depth_m;
};

// What the robot's sensors gave at one instant, with the ground truth a simulation or a recorded
// dataset knows: the one frame type of a live simulation (sim::Episode), a dataset replay
// (DatasetFrameSource) and a test's synthetic frames, so detection and localization see the same
// data whichever produced it.
struct Frame {
  int index = 0;           // trajectory (or dataset) frame index, what reports call "frame".
  double timestamp = 0.0;  // seconds on the source's clock (a dataset's: since its path start).
  Pose2 T_world_robot;     // ground truth, robot in W.
  // The odometry readings from the previous frame of the sequence to this one: the first is
  // the last reading at or before the previous frame (it marks the start, see OdometrySample),
  // the last is at this frame. Empty for the first frame of a sequence.
  std::vector<OdometrySample> odometry;
  // May be empty (no camera, or a source that skipped rendering).
  Panorama panorama;
  FrameAnnotations annotations;
  // One scan per laser of the source (FrameSource::num_lasers), in the source's order; empty
  // when the source does not cast its lasers.
  std::vector<LaserScan> scans;
  // The perspective camera's image, when the source has one and was asked for it.
  std::optional<CameraFrame> camera;
  // A kidnapping: the robot was carried here while the odometry reported an ordinary step.
  bool teleported = false;
};

// A sequence of frames. Implemented by a live simulation (sim::Episode), a recorded dataset
// (DatasetFrameSource in core/dataset.h) and tests (frames made up without rendering), so the
// closed loop runs one code path for all of them.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // The next frame, or nullopt after the last one. Throws InputError for bad recorded data and
  // std::runtime_error for simulation failures.
  virtual std::optional<Frame> Next() = 0;
  // How many frames Next() gives in all.
  virtual int num_frames() const = 0;
  // The camera of the frames' panoramas and its height above the floor (metres).
  virtual const PanoramaCamera& camera() const = 0;
  virtual double camera_height_m() const = 0;
};

}  // namespace semloc
