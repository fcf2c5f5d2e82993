#include "sim/internal/view_layout.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/angles.h"

namespace semloc::sim::internal {
namespace {

// Rows of a rotation from camera axes to eye axes, given the eye's right, up and -forward.
Eigen::Matrix3d EyeRotation(const Eigen::Vector3d& right, const Eigen::Vector3d& up,
                            const Eigen::Vector3d& forward) {
  Eigen::Matrix3d rotation;
  rotation.row(0) = right.transpose();
  rotation.row(1) = up.transpose();
  rotation.row(2) = -forward.transpose();
  return rotation;
}

// Sizes a view to cover [left, right] x [bottom, top] (tan units) at the focal lengths, plus
// margins.
PerspectiveView SizedView(const Eigen::Matrix3d& R_eye_camera, double focal_x_px, double focal_y_px,
                          double left, double right, double bottom, double top, int margin_px) {
  PerspectiveView view;
  view.R_eye_camera = R_eye_camera;
  view.focal_x_px = focal_x_px;
  view.focal_y_px = focal_y_px;
  const double core_width = (right - left) * focal_x_px;
  const double core_height = (top - bottom) * focal_y_px;
  view.width = static_cast<int>(std::ceil(core_width - 1e-9)) + 2 * margin_px;
  view.height = static_cast<int>(std::ceil(core_height - 1e-9)) + 2 * margin_px;
  view.cx = 0.5 * (view.width - core_width) - left * focal_x_px;
  view.cy = 0.5 * (view.height - core_height) - bottom * focal_y_px;
  return view;
}

// Which view covers which directions: `side_views` sectors of bearing, each 2 half_sector wide
// and centred at bearing 2 pi k / side_views, up to elevation +-cap; the up (down) view, if
// there is one, beyond.
struct Coverage {
  int side_views = 0;
  double half_sector = 0.0;  // radians.
  double cap = 0.0;          // radians.
  bool up_view = false;
  bool down_view = false;
};

Coverage CoverageOf(const PanoramaCamera& camera, const ViewLayoutOptions& options) {
  Coverage coverage;
  coverage.side_views = options.side_views;
  coverage.half_sector = kPi / options.side_views;
  coverage.cap = options.max_side_elevation;
  coverage.up_view = camera.max_elevation > coverage.cap;
  coverage.down_view = camera.min_elevation < -coverage.cap;
  return coverage;
}

// The side views in sector order, then the up and the down view where there are any.
std::vector<PerspectiveView> MakeViews(const PanoramaCamera& camera,
                                       const ViewLayoutOptions& options, const Coverage& coverage) {
  const int n = coverage.side_views;
  // Match the panorama's sampling density at the view centre in both directions.
  const double horizontal_density = camera.width / kTwoPi;  // px per radian at the horizon.
  const double vertical_density =
      camera.model == PanoramaModel::kCylindrical
          ? camera.height / (std::tan(camera.max_elevation) - std::tan(camera.min_elevation))
          : camera.height / (camera.max_elevation - camera.min_elevation);
  // Side views: at the view centre a pixel spans what a panorama pixel spans (times the scale);
  // towards the sector edges the perspective makes them smaller. The up and down views look
  // where the panorama's columns crowd together, so they take the finer of the two.
  const double focal_x_px = options.resolution_scale * horizontal_density;
  const double focal_y_px = options.resolution_scale * vertical_density;
  const double focal_cap_px = std::max(focal_x_px, focal_y_px);

  // Above `cap` (below -cap) the up (down) view takes over; its square frustum of half-size
  // cot(cap) holds every direction at or beyond cap at any bearing.
  const double cap = coverage.cap;
  const bool up_view = coverage.up_view;
  const bool down_view = coverage.down_view;
  const double cap_half_size = 1.0 / std::tan(cap);
  const double half_sector = coverage.half_sector;
  const double edge = 1.0 / std::cos(half_sector);  // tan grows by this at the sector edges.
  const double top = std::tan(up_view ? cap : camera.max_elevation) * edge;
  const double bottom = std::tan(down_view ? -cap : camera.min_elevation) * edge;
  const double half_width = std::tan(half_sector);

  std::vector<PerspectiveView> views;
  const Eigen::Vector3d z_up = Eigen::Vector3d::UnitZ();
  for (int k = 0; k < n; ++k) {
    const double bearing = kTwoPi * k / n;
    const Eigen::Vector3d forward(std::cos(bearing), std::sin(bearing), 0.0);
    const Eigen::Vector3d right(std::sin(bearing), -std::cos(bearing), 0.0);
    views.push_back(SizedView(EyeRotation(right, z_up, forward), focal_x_px, focal_y_px,
                              -half_width, half_width, bottom, top, options.margin_px));
  }
  const Eigen::Vector3d x_forward = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y_left = Eigen::Vector3d::UnitY();
  if (up_view) {  // looking up, forward at the top of the view.
    views.push_back(SizedView(EyeRotation(y_left, x_forward, z_up), focal_cap_px, focal_cap_px,
                              -cap_half_size, cap_half_size, -cap_half_size, cap_half_size,
                              options.margin_px));
  }
  if (down_view) {  // looking down, forward at the top of the view.
    views.push_back(SizedView(EyeRotation(-y_left, x_forward, -z_up), focal_cap_px, focal_cap_px,
                              -cap_half_size, cap_half_size, -cap_half_size, cap_half_size,
                              options.margin_px));
  }
  return views;
}

// Places the views side by side from atlas column 0 and sizes the atlas. Throws
// std::invalid_argument if it exceeds 16384 px.
void PlaceInAtlas(const PanoramaCamera& camera, ViewLayout& layout) {
  for (PerspectiveView& view : layout.views) {
    view.atlas_x = layout.atlas_width;
    layout.atlas_width += view.width;
    layout.atlas_height = std::max(layout.atlas_height, view.height);
  }
  if (layout.atlas_width > 16384 || layout.atlas_height > 16384) {
    throw std::invalid_argument("panorama of " + std::to_string(camera.width) + " x " +
                                std::to_string(camera.height) + " px needs a view atlas of " +
                                std::to_string(layout.atlas_width) + " x " +
                                std::to_string(layout.atlas_height) +
                                " px, more than 16384 (reduce the size or resolution_scale)");
  }
}

// Index into the views of the one that owns the direction.
int ViewOfDirection(const Coverage& coverage, double bearing, double elevation) {
  const int n = coverage.side_views;
  if (coverage.up_view && elevation > coverage.cap) return n;
  if (coverage.down_view && elevation < -coverage.cap) return n + (coverage.up_view ? 1 : 0);
  // Sector k is centred at bearing 2 pi k / n.
  const double turns = std::floor(bearing / (2.0 * coverage.half_sector) + 0.5);
  int index = static_cast<int>(turns) % n;
  if (index < 0) index += n;
  return index;
}

// Resampling tables: the panorama pixel centre's ray, into the view that owns it.
void FillResamplingTables(const PanoramaCamera& camera, const Coverage& coverage,
                          ViewLayout& layout) {
  cv::Mat bilinear(camera.height, camera.width, CV_32FC2);
  layout.nearest_xy.create(camera.height, camera.width, CV_16SC2);
  layout.nearest_offset.create(camera.height, camera.width, CV_32FC2);
  layout.atlas_weights.assign(static_cast<size_t>(layout.atlas_width) * layout.atlas_height, 0);
  for (int v = 0; v < camera.height; ++v) {
    const double elevation = camera.ElevationOfRow(v);
    for (int u = 0; u < camera.width; ++u) {
      const double bearing = camera.BearingOfColumn(u);
      const Eigen::Vector3d ray = camera.RayOfPixel(u + 0.5, v + 0.5);
      const PerspectiveView& view = layout.views[ViewOfDirection(coverage, bearing, elevation)];
      const Eigen::Vector3d eye = view.R_eye_camera * ray;
      const double x = view.cx + view.focal_x_px * eye.x() / -eye.z();
      const double y = view.cy + view.focal_y_px * eye.y() / -eye.z();
      bilinear.at<cv::Vec2f>(v, u) =
          cv::Vec2f(static_cast<float>(view.atlas_x + x - 0.5), static_cast<float>(y - 0.5));
      const int column = std::clamp(static_cast<int>(std::floor(x)), 0, view.width - 1);
      const int row = std::clamp(static_cast<int>(std::floor(y)), 0, view.height - 1);
      layout.nearest_xy.at<cv::Vec2s>(v, u) =
          cv::Vec2s(static_cast<short>(view.atlas_x + column), static_cast<short>(row));
      layout.nearest_offset.at<cv::Vec2f>(v, u) =
          cv::Vec2f(static_cast<float>(x - column - 0.5), static_cast<float>(y - row - 0.5));
      ++layout.atlas_weights[static_cast<size_t>(row) * layout.atlas_width + view.atlas_x + column];
    }
  }
  cv::convertMaps(bilinear, cv::Mat(), layout.bilinear_xy, layout.bilinear_fraction, CV_16SC2);
}

}  // namespace

ViewLayout MakeViewLayout(const PanoramaCamera& camera, const ViewLayoutOptions& options) {
  const int n = options.side_views;
  if (n != 4 && n != 6 && n != 8) throw std::invalid_argument("side_views must be 4, 6 or 8");
  const Coverage coverage = CoverageOf(camera, options);
  ViewLayout layout;
  layout.views = MakeViews(camera, options, coverage);
  PlaceInAtlas(camera, layout);
  FillResamplingTables(camera, coverage, layout);
  return layout;
}

ViewLayout MakePinholeLayout(const PinholeCamera& camera, const Eigen::Matrix3d& R_robot_optical) {
  PerspectiveView view;
  // GL's eye frame is the optical frame with y and z negated (y up, looking along -z).
  view.R_eye_camera = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal() * R_robot_optical.transpose();
  view.focal_x_px = camera.fx;
  view.focal_y_px = camera.fy;
  view.cx = camera.cx;
  view.cy = camera.height - camera.cy;  // from the bottom edge.
  view.width = camera.width;
  view.height = camera.height;
  ViewLayout layout;
  layout.views.push_back(view);
  layout.atlas_width = camera.width;
  layout.atlas_height = camera.height;
  layout.atlas_weights.assign(static_cast<size_t>(camera.width) * camera.height, 1);
  return layout;
}

}  // namespace semloc::sim::internal
