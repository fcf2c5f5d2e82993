// The fast path of the weights (seed 000 eq. 6-7). Eq. 7's max over a class's bumps equals, for
// bumps of one width, the nearest bump at each bin. So s and e are the sums of every bump's own
// inner products (table lookups), minus, for each pair of neighbouring bumps closer than their
// two supports, each bump's part beyond the midpoint, where its neighbour is the max. Only those
// overlap bins are evaluated.
#include <algorithm>
#include <cstdint>

#include "core/angles.h"
#include "localization/internal/fast_math.h"
#include "localization/internal/likelihood.h"

namespace semloc::localization::internal {
namespace {

// A cell's candidates are tested at once (vectorised) up to this many.
constexpr int kMaxCandidates = 512;
// More than this many visible instances of a class: the rest are ignored; no shipped map comes
// close.
constexpr int kMaxBearings = 64;

// floor() for values well within int range, without the library call's generality.
inline int FloorToInt(double value) {
  const int i = static_cast<int>(value);
  return i - (value < i ? 1 : 0);
}

// Where a pose falls on the visibility grid.
struct PoseQuery {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double range2 = 0.0;  // squared visibility range.
  // Inside the grid: the cell's candidate lists. Outside (a particle driven off the sampled
  // area): every instance, with the nearest cell's visibility.
  bool inside = false;
  std::size_t cell_index = 0;
  const unsigned char* vis_row = nullptr;
};

// The bearing (relative to the pose's yaw, in [-pi, pi)) and range test of every candidate of
// the pose's cell, in float.
struct CellCandidates {
  alignas(16) float bearing[kMaxCandidates];
  alignas(16) std::int32_t in_range[kMaxCandidates];
  std::uint32_t first = 0;  // index of the cell's first candidate.
};

// Fills `out` for the pose's cell; false (out unusable) if the cell has too many candidates.
bool TabulateCandidates(const VisibilityTable& vis, const PoseQuery& q, CellCandidates& out) {
  const int num_classes = vis.num_classes();
  out.first = vis.candidate_start()[q.cell_index * num_classes];
  const int m = static_cast<int>(vis.candidate_start()[(q.cell_index + 1) * num_classes]) -
                static_cast<int>(out.first);
  if (m > kMaxCandidates) return false;
  // Gathered from the (small, cache-resident) landmark arrays, offsets in double first so
  // float keeps millimetres anywhere on the floor.
  alignas(16) float cdx[kMaxCandidates], cdy[kMaxCandidates], cdz2[kMaxCandidates];
  const std::uint16_t* list = vis.candidates() + out.first;
  const double* landmark_x = vis.landmark_x();
  const double* landmark_y = vis.landmark_y();
  const double* landmark_dz2 = vis.landmark_dz2();
  for (int j = 0; j < m; ++j) {
    const int l = list[j];
    cdx[j] = static_cast<float>(landmark_x[l] - q.x);
    cdy[j] = static_cast<float>(landmark_y[l] - q.y);
    cdz2[j] = static_cast<float>(landmark_dz2[l]);
  }
  const float yawf = static_cast<float>(q.yaw);
  const float range2f = static_cast<float>(q.range2);
  constexpr float kPif = 3.14159265358979f, kTwoPif = 6.28318530717959f;
  for (int j = 0; j < m; ++j) {
    const float dx = cdx[j], dy = cdy[j];
    out.in_range[j] = dx * dx + dy * dy + cdz2[j] <= range2f ? 1 : 0;
    float b = FastAtan2f(dy, dx) - yawf;
    b -= b >= kPif ? kTwoPif : 0.0f;
    b += b < -kPif ? kTwoPif : 0.0f;
    out.bearing[j] = b;
  }
  return true;
}

// The bearings (relative to yaw) of one class's candidates that are in range, from the pose's
// tabulated cell; `class_start` points at the class's entry in the candidate offsets. Returns
// how many it wrote to `bearings`.
int GatherTabulated(const CellCandidates& cand, const std::uint32_t* class_start,
                    double* bearings) {
  int count = 0;
  const int end = static_cast<int>(class_start[1] - cand.first);
  // Branch-free: in-range flags are unpredictable.
  for (int j = static_cast<int>(class_start[0] - cand.first); j < end && count < kMaxBearings;
       ++j) {
    bearings[count] = cand.bearing[j];
    count += cand.in_range[j];
  }
  return count;
}

// The same without a tabulated cell: the cell's candidates one by one inside the grid, every
// instance of the class (with the nearest cell's occlusion) outside.
int GatherBearings(const VisibilityTable& vis, int cls, const PoseQuery& q, double* bearings) {
  const double* landmark_x = vis.landmark_x();
  const double* landmark_y = vis.landmark_y();
  const double* landmark_dz2 = vis.landmark_dz2();
  int count = 0;
  auto consider = [&](int l) {
    const double dx = landmark_x[l] - q.x, dy = landmark_y[l] - q.y;
    if (dx * dx + dy * dy + landmark_dz2[l] > q.range2) return;
    bearings[count++] = WrapNear(FastAtan2(dy, dx) - q.yaw);
  };
  if (q.inside) {
    const std::size_t k = q.cell_index * vis.num_classes() + cls;
    const std::uint32_t end = vis.candidate_start()[k + 1];
    const std::uint16_t* candidates = vis.candidates();
    for (std::uint32_t j = vis.candidate_start()[k]; j < end && count < kMaxBearings; ++j) {
      consider(candidates[j]);
    }
  } else {
    for (int l : vis.landmarks_of_class(cls)) {
      if (count == kMaxBearings) break;
      if (q.vis_row && !q.vis_row[l]) continue;
      consider(l);
    }
  }
  return count;
}

// Adds each bump's own products with the observation (s) and itself (e), from the tables.
void AddBumps(const ObservedClass& oc, const double* bearings, int count, double& s, double& e) {
  const double w = oc.bin_width;
  const double table_scale = kSubsamples / w;
  const int table_size = oc.num_bins * kSubsamples;
  for (int k = 0; k < count; ++k) {
    // bearing in [-pi, pi): table position t in [0, table_size].
    const double t = (bearings[k] + kPi) * table_scale;
    int i0 = static_cast<int>(t);
    const double f = t - i0;
    if (i0 >= table_size) i0 -= table_size;
    const int i1 = i0 + 1 == table_size ? 0 : i0 + 1;
    s += oc.correlation[i0] + f * (oc.correlation[i1] - oc.correlation[i0]);
    // Energy is periodic in the offset from a bin centre (table index b * M + M / 2).
    const unsigned j = static_cast<unsigned>(i0 + kSubsamples / 2) % kSubsamples;
    e += oc.energy[j] + f * (oc.energy[j + 1] - oc.energy[j]);
  }
}

// Sorts `bearings` and, for each pair of neighbouring bumps closer than their two supports,
// subtracts each bump's products beyond the pair's midpoint from s and e.
void SubtractOverlaps(const ObservedClass& oc, double* bearings, int count, double& s, double& e) {
  // Insertion sort: a handful of bearings.
  for (int k = 1; k < count; ++k) {
    const double v = bearings[k];
    int m = k - 1;
    while (m >= 0 && bearings[m] > v) {
      bearings[m + 1] = bearings[m];
      --m;
    }
    bearings[m + 1] = v;
  }
  const double w = oc.bin_width;
  const double reach = (oc.half_bins + 1) * w;
  const std::vector<double>& z = *oc.values;
  const int bins = oc.num_bins;
  const double* kernel = oc.kernel.data();
  const double kernel_scale = kSubsamples / w;
  const double kernel_centre = (oc.half_bins + 1) * kSubsamples + 1;
  const int kernel_last = static_cast<int>(oc.kernel.size()) - 2;
  // Subtracts bump `centre`'s products on bins first..last (unwrapped indices); g from the
  // kernel table, interpolated (relative error ~5e-5 of the peak), so no exp per bin.
  auto subtract = [&](double centre, int first, int last) {
    if (last < first) return;
    const double u = (-kPi + (first + 0.5) * w - centre) * kernel_scale + kernel_centre;
    int o = static_cast<int>(u);
    const double f = u - o;
    // first is within a turn of [0, bins).
    int bin = first < 0 ? first + bins : (first >= bins ? first - bins : first);
    for (int k = first; k <= last; ++k, o += kSubsamples) {
      const int oo = std::clamp(o, 0, kernel_last);
      const double g = kernel[oo] + f * (kernel[oo + 1] - kernel[oo]);
      s -= z[bin] * g;
      e -= g * g;
      if (++bin == bins) bin = 0;
    }
  };
  const double to_index = 1.0 / w;
  for (int k = 0; k < count; ++k) {
    const double a = bearings[k];
    const double b = k + 1 < count ? bearings[k + 1] : bearings[0] + kTwoPi;
    if (b - a >= 2.0 * reach) continue;
    const double mid = 0.5 * (a + b);
    // Bin centres -pi + (i + 0.5) w: a's excess is centres in (mid, a + reach], b's in
    // [b - reach, mid].
    const double u_mid = (mid + kPi) * to_index - 0.5;
    const int mid_bin = FloorToInt(u_mid);
    subtract(a, mid_bin + 1, FloorToInt((a + reach + kPi) * to_index - 0.5));
    subtract(b, -FloorToInt(-((b - reach + kPi) * to_index - 0.5)), mid_bin);
  }
}

}  // namespace

double LikelihoodModel::Fast(double x, double y, double yaw,
                             const std::vector<ObservedClass>& observed,
                             const VisibilityTable& visibility, const FloorPlan* floor_plan) const {
  PoseQuery q;
  q.x = x;
  q.y = y;
  q.yaw = yaw;
  q.range2 = visibility.range_m() * visibility.range_m();
  const double cell = visibility.cell_m();
  const int cols = visibility.cols(), rows = visibility.rows();
  const double fx = (x - visibility.origin().x()) / cell, fy = (y - visibility.origin().y()) / cell;
  q.inside = fx >= 0.0 && fy >= 0.0 && fx < cols && fy < rows;
  const int col = std::clamp(static_cast<int>(fx), 0, cols - 1);
  const int row = std::clamp(static_cast<int>(fy), 0, rows - 1);
  q.cell_index = static_cast<std::size_t>(row) * cols + col;
  q.vis_row = visibility.visible_row(q.cell_index);
  CellCandidates cand;
  const bool vectorised = q.inside && TabulateCandidates(visibility, q, cand);
  const std::uint32_t* cell_start =
      visibility.candidate_start() + q.cell_index * visibility.num_classes();
  double s = 0.0, e = 0.0;
  int n = 0;
  double bearings[kMaxBearings];
  for (const ObservedClass& oc : observed) {
    const int cls = oc.class_id - 1;
    const int count = vectorised ? GatherTabulated(cand, cell_start + cls, bearings)
                                 : GatherBearings(visibility, cls, q, bearings);
    if (count == 0) continue;
    n += count;
    AddBumps(oc, bearings, count, s, e);
    if (count == 1) continue;
    SubtractOverlaps(oc, bearings, count, s, e);
  }
  const double unit = observed.empty() ? 1.0 : observed.front().unit_energy;
  double log_likelihood = Combine(s / unit, e / unit, n);
  if (floor_plan && !floor_plan->IsFree({x, y})) log_likelihood -= options_.occupied_log_penalty;
  return log_likelihood;
}

void LikelihoodModel::Compute(const PoseArrays& poses, const std::vector<BearingHeatmap>& heatmaps,
                              const std::vector<ObservedClass>& observed,
                              const VisibilityTable& visibility, const FloorPlan* floor_plan,
                              double* out) const {
  bool fast = true;
  for (const ObservedClass& oc : observed) fast = fast && oc.fast;
  const int n = poses.size();
  const std::vector<double>&x = poses.x, &y = poses.y, &yaw = poses.yaw;
  if (!fast) {
    for (int i = 0; i < n; ++i)
      out[i] = Naive(x[i], y[i], yaw[i], heatmaps, visibility, floor_plan);
    return;
  }
  // Visit the particles cell by cell (a counting sort on a coarse grid): the cells' candidate
  // lists and visibility rows are then read in order instead of at random across megabytes.
  const int cols = visibility.cols(), rows = visibility.rows();
  const Eigen::Vector2d origin = visibility.origin();
  const int cells = cols * rows;
  std::vector<int>&start = scratch_cell_start_, &order = scratch_order_;
  start.assign(cells + 2, 0);
  order.resize(n);
  const double inv_cell = 1.0 / visibility.cell_m();
  auto cell_of = [&](int i) {
    const double fx = (x[i] - origin.x()) * inv_cell, fy = (y[i] - origin.y()) * inv_cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < cols && fy < rows)) return cells;
    return static_cast<int>(fy) * cols + static_cast<int>(fx);
  };
  for (int i = 0; i < n; ++i) ++start[cell_of(i) + 1];
  for (int c = 0; c <= cells; ++c) start[c + 1] += start[c];
  for (int i = 0; i < n; ++i) order[start[cell_of(i)]++] = i;
  for (int j = 0; j < n; ++j) {
    const int i = order[j];
    out[i] = Fast(x[i], y[i], yaw[i], observed, visibility, floor_plan);
  }
}

}  // namespace semloc::localization::internal
