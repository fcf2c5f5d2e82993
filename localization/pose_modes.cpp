#include "localization/pose_modes.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace semloc::localization {
namespace {

// floor() for values well within int range, without the library call's generality.
inline int FloorToInt(double value) {
  const int i = static_cast<int>(value);
  return i - (value < i ? 1 : 0);
}

// The cells the weights are binned on.
struct ModeGrid {
  Eigen::Vector2d origin;
  double cell = 1.0;
  int cols = 1, rows = 1;

  Eigen::Vector2d CentreOf(int idx) const {
    return Eigen::Vector2d(origin.x() + (idx % cols + 0.5) * cell,
                           origin.y() + (idx / cols + 0.5) * cell);
  }
};

// Per cell, the fraction of the total weight in its 3 x 3 neighbourhood.
std::vector<double> BoxMass(const ModeGrid& grid, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& w,
                            double total) {
  const int n = static_cast<int>(x.size());
  const int cols = grid.cols, rows = grid.rows;
  std::vector<double> mass(static_cast<std::size_t>(cols) * rows, 0.0);
  // Multiplications, not divisions: three divides per particle were most of this function.
  const double inv_cell = 1.0 / grid.cell, inv_total = 1.0 / total;
  for (int i = 0; i < n; ++i) {
    const int c = std::clamp(FloorToInt((x[i] - grid.origin.x()) * inv_cell), 0, cols - 1);
    const int r = std::clamp(FloorToInt((y[i] - grid.origin.y()) * inv_cell), 0, rows - 1);
    mass[static_cast<std::size_t>(r) * cols + c] += w[i] * inv_total;
  }
  std::vector<double> box(mass.size(), 0.0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double sum = 0.0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr >= 0 && cc >= 0 && rr < rows && cc < cols)
            sum += mass[static_cast<std::size_t>(rr) * cols + cc];
        }
      }
      box[static_cast<std::size_t>(r) * cols + c] = sum;
    }
  }
  return box;
}

// Local maxima of the box mass holding at least min_mass, heaviest first (ties go to the lower
// index so a plateau gives one); `best_cell` gets the heaviest cell overall.
std::vector<int> HeavyLocalMaxima(const ModeGrid& grid, const std::vector<double>& box,
                                  double min_mass, int& best_cell) {
  const int cols = grid.cols, rows = grid.rows;
  std::vector<int> peaks;
  best_cell = 0;
  for (int idx = 0; idx < rows * cols; ++idx) {
    if (box[idx] > box[best_cell]) best_cell = idx;
    if (box[idx] < min_mass) continue;
    const int r = idx / cols, c = idx % cols;
    bool is_max = true;
    for (int dr = -1; dr <= 1 && is_max; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
        const int other = rr * cols + cc;
        if (box[other] > box[idx] || (box[other] == box[idx] && other < idx)) {
          is_max = false;
          break;
        }
      }
    }
    if (is_max) peaks.push_back(idx);
  }
  std::sort(peaks.begin(), peaks.end(), [&](int a, int b) { return box[a] > box[b]; });
  return peaks;
}

// The weighted mean pose of the particles within `radius` of `centre`.
PoseMode ModeAt(const Eigen::Vector2d& centre, double radius, const std::vector<double>& x,
                const std::vector<double>& y, const std::vector<double>& yaw,
                const std::vector<double>& w, double total) {
  const int n = static_cast<int>(x.size());
  double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double dx = x[i] - centre.x(), dy = y[i] - centre.y();
    if (dx * dx + dy * dy > radius * radius) continue;
    sw += w[i];
    sx += w[i] * x[i];
    sy += w[i] * y[i];
    sc += w[i] * std::cos(yaw[i]);
    ss += w[i] * std::sin(yaw[i]);
    ++count;
  }
  PoseMode mode;
  if (sw > 0.0)
    mode.pose = Pose2{sx / sw, sy / sw, WrapAngle(std::atan2(ss, sc))};
  else
    mode.pose = Pose2{centre.x(), centre.y(), 0.0};
  mode.mass = sw / total;
  mode.num_particles = count;
  return mode;
}

}  // namespace

PoseModes FindPoseModes(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& yaw, const std::vector<double>& w, double total,
                        const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                        const PoseModeOptions& options) {
  ModeGrid grid;
  grid.origin = area_min;
  grid.cell = options.cell_m;
  grid.cols = std::max(1, static_cast<int>(std::ceil((area_max.x() - area_min.x()) / grid.cell)));
  grid.rows = std::max(1, static_cast<int>(std::ceil((area_max.y() - area_min.y()) / grid.cell)));
  const std::vector<double> box = BoxMass(grid, x, y, w, total);
  int best_cell = 0;
  const std::vector<int> peaks = HeavyLocalMaxima(grid, box, options.min_mass, best_cell);
  const double radius = std::max(0.5 * options.separation_m, 1.5 * grid.cell);
  PoseModes result;
  std::vector<Eigen::Vector2d> kept_centres;
  for (int idx : peaks) {
    const Eigen::Vector2d centre = grid.CentreOf(idx);
    bool far = true;
    for (const Eigen::Vector2d& k : kept_centres) {
      if ((k - centre).norm() < options.separation_m) far = false;
    }
    if (!far) continue;
    kept_centres.push_back(centre);
    result.modes.push_back(ModeAt(centre, radius, x, y, yaw, w, total));
  }
  std::sort(result.modes.begin(), result.modes.end(),
            [](const PoseMode& a, const PoseMode& b) { return a.mass > b.mass; });
  result.estimate = result.modes.empty()
                        ? ModeAt(grid.CentreOf(best_cell), radius, x, y, yaw, w, total).pose
                        : result.modes.front().pose;
  return result;
}

}  // namespace semloc::localization
