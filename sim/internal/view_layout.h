#pragma once

// For sim/*.cpp only: how a panorama is assembled from perspective views, and the resampling
// tables from those views to the panorama. No GL here, so it is testable without a context.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/panorama_camera.h"
#include "core/pinhole_camera.h"

namespace semloc::sim::internal {

// One perspective view around the camera centre, drawn into its own rectangle of the atlas
// (one framebuffer holding every view side by side, so one glReadPixels per target reads
// them all). Pixel coordinates of a view are continuous, origin at its bottom-left corner
// (GL window convention), pixel (i, j) centred at (i + 0.5, j + 0.5).
struct PerspectiveView {
  // Rotation from the camera frame (axes of R: x forward, y left, z up) to the GL eye frame
  // of this view (x right, y up, looking along -z). A proper rotation.
  Eigen::Matrix3d R_eye_camera = Eigen::Matrix3d::Identity();
  double focal_x_px = 1.0;  // pixels per unit of tan, horizontally.
  double focal_y_px = 1.0;  // pixels per unit of tan, vertically.
  double cx = 0.0;          // principal point, view pixels from the left edge.
  double cy = 0.0;          // principal point, view pixels from the bottom edge.
  int atlas_x = 0;          // left edge of the view in the atlas; views start at atlas row 0.
  int width = 0;
  int height = 0;

  // Frustum extents on the plane at distance 1 (tan units).
  double left() const { return -cx / focal_x_px; }
  double right() const { return (width - cx) / focal_x_px; }
  double bottom() const { return -cy / focal_y_px; }
  double top() const { return (height - cy) / focal_y_px; }
};

// Options for the view set (mirrored by RendererOptions).
struct ViewLayoutOptions {
  int side_views = 4;  // views around the horizon: 4, 6 or 8.
  // View pixels per panorama pixel at each side view's centre, separately in x and y (so
  // view pixels are not square).
  double resolution_scale = 1.0;
  int margin_px = 2;  // overlap drawn around each view for bilinear sampling.
  // Side views reach up (down) to this elevation, radians in [pi/4, 80 deg]; an up (down)
  // view is added only when the camera sees beyond it.
  double max_side_elevation = 1.0471975511965976;  // 60 deg.
};

// The views covering a camera's whole field of view, and the tables that resample the atlas
// (as read back by glReadPixels: row 0 at the bottom) into the panorama.
struct ViewLayout {
  std::vector<PerspectiveView> views;
  int atlas_width = 0;
  int atlas_height = 0;
  // cv::remap tables for the panorama: fixed-point bilinear (CV_16SC2 + CV_16UC1) and
  // integer nearest (CV_16SC2).
  cv::Mat bilinear_xy, bilinear_fraction;
  cv::Mat nearest_xy;
  // Per panorama pixel (CV_32FC2): where its ray meets the atlas, minus the centre of the
  // nearest pixel (atlas pixels, x right, y up), in [-0.5, 0.5].
  cv::Mat nearest_offset;
  // For each atlas pixel (row-major, row 0 at the bottom): how many panorama pixels take
  // their nearest-neighbour value from it. Summing it over a landmark's atlas pixels gives
  // the panorama pixels the landmark covers, exactly as the nearest resampling would.
  std::vector<std::uint32_t> atlas_weights;
};

// Builds the views for `camera`: `side_views` views around the horizon, each covering its
// sector of bearings and the camera's elevation range up to +-max_side_elevation, plus an up
// (down) view when the camera sees above (below) that.
ViewLayout MakeViewLayout(const PanoramaCamera& camera, const ViewLayoutOptions& options);

// One view that is the perspective camera itself: its pixels are the image's (flipped
// vertically, as GL counts rows from the bottom), so no resampling; every atlas weight is 1.
// R_robot_optical turns the camera's optical frame (x right, y down, z forward) into the robot
// frame R. The remap tables stay empty.
ViewLayout MakePinholeLayout(const PinholeCamera& camera, const Eigen::Matrix3d& R_robot_optical);

}  // namespace semloc::sim::internal
