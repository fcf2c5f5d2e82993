#include "stress/ambiguity_oracle.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"

namespace semloc::stress {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Cells by integer grid index, for neighbours and "is this on the free floor".
std::int64_t Key(std::int64_t ix, std::int64_t iy) { return (ix << 32) ^ (iy & 0xffffffff); }

std::int64_t CellKey(const Eigen::Vector2d& p, double cell_m) {
  return Key(std::llround(p.x() / cell_m), std::llround(p.y() / cell_m));
}

// The largest bearing residual of pairing a's and b's sightings class by class (each class's
// bearings in circular order, the best rotation of the pairing), or +inf if the classes or
// counts differ. Both sorted by class, then bearing. `pairing` (if given) gets, per sighting of
// a, the index of its partner in b.
double MatchResidual(const PerfectObservation& a, const PerfectObservation& b,
                     std::vector<int>* pairing = nullptr) {
  if (a.sightings.size() != b.sightings.size()) return kInf;
  if (pairing) pairing->assign(a.sightings.size(), -1);
  double worst = 0.0;
  size_t i = 0;
  while (i < a.sightings.size()) {
    const int c = a.sightings[i].class_id;
    size_t end = i;
    while (end < a.sightings.size() && a.sightings[end].class_id == c) ++end;
    const size_t n = end - i;
    if (b.sightings[i].class_id != c || b.sightings[end - 1].class_id != c ||
        (end < b.sightings.size() && b.sightings[end].class_id == c)) {
      return kInf;
    }
    double best = kInf;
    size_t best_shift = 0;
    for (size_t shift = 0; shift < n; ++shift) {
      double residual = 0.0;
      for (size_t k = 0; k < n && residual < best; ++k) {
        residual =
            std::max(residual, std::abs(WrapAngle(a.sightings[i + k].bearing_rad -
                                                  b.sightings[i + (k + shift) % n].bearing_rad)));
      }
      if (residual < best) best = residual, best_shift = shift;
    }
    if (pairing) {
      for (size_t k = 0; k < n; ++k) (*pairing)[i + k] = static_cast<int>(i + (k + best_shift) % n);
    }
    worst = std::max(worst, best);
    i = end;
  }
  return worst;
}

// Gauss-Newton on (x, y, yaw) for the bearings `truth` of the paired landmarks at `points`
// (world xy): the pose from which they line up best. Returns the largest residual left.
double Refine(const std::vector<double>& truth, const std::vector<Eigen::Vector2d>& points,
              Pose2& pose) {
  const auto residuals = [&](const Pose2& p, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) {
    r.resize(static_cast<Eigen::Index>(truth.size()));
    if (jacobian) jacobian->resize(r.size(), 3);
    for (size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector2d d = points[i] - Eigen::Vector2d(p.x, p.y);
      const auto k = static_cast<Eigen::Index>(i);
      r[k] = WrapAngle(std::atan2(d.y(), d.x()) - p.yaw - truth[i]);
      if (jacobian) {
        const double q = std::max(d.squaredNorm(), 1e-9);
        jacobian->row(k) << d.y() / q, -d.x() / q, -1.0;
      }
    }
  };
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  for (int iteration = 0; iteration < 6 && truth.size() >= 3; ++iteration) {
    residuals(pose, r, &j);
    const Eigen::Vector3d step = (j.transpose() * j).ldlt().solve(-j.transpose() * r);
    if (!step.allFinite()) break;
    pose = {pose.x + step.x(), pose.y + step.y(), WrapAngle(pose.yaw + step.z())};
    if (step.norm() < 1e-7) break;
  }
  residuals(pose, r, nullptr);
  return r.size() == 0 ? 0.0 : r.cwiseAbs().maxCoeff();
}

PerfectObservation Sorted(PerfectObservation o) {
  std::sort(o.sightings.begin(), o.sightings.end(),
            [](const PerfectObservation::Sighting& a, const PerfectObservation::Sighting& b) {
              return a.class_id != b.class_id ? a.class_id < b.class_id
                                              : a.bearing_rad < b.bearing_rad;
            });
  return o;
}

bool SamePose(const Pose2& a, const Pose2& b, const AmbiguityOracleOptions& o) {
  return std::hypot(a.x - b.x, a.y - b.y) <= o.same_pose_m &&
         std::abs(WrapAngle(a.yaw - b.yaw)) <= DegToRad(o.same_pose_deg);
}

// The far aliases of `set` (indices `far`) that a track reaches from `tracked` (the previous
// step's) moved by `step_motion`: within cluster_m and half of same_pose_deg. Marks their
// clusters in `cluster_tracked`.
std::vector<Pose2> Track(const std::vector<Pose2>& tracked, const Pose2& step_motion,
                         const AliasSet& set, const std::vector<int>& far,
                         const AmbiguityOracleOptions& options,
                         std::vector<bool>& cluster_tracked) {
  std::unordered_map<std::int64_t, std::vector<Pose2>> predicted;
  for (const Pose2& t : tracked) {
    const Pose2 p = t * step_motion;
    predicted[CellKey({p.x, p.y}, options.cluster_m)].push_back(p);
  }
  std::vector<Pose2> next;
  for (int a : far) {
    const Pose2& pose = set.aliases[a];
    const std::int64_t ix = std::llround(pose.x / options.cluster_m);
    const std::int64_t iy = std::llround(pose.y / options.cluster_m);
    bool reached = false;
    for (std::int64_t dx = -1; dx <= 1 && !reached; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && !reached; ++dy) {
        const auto found = predicted.find(Key(ix + dx, iy + dy));
        if (found == predicted.end()) continue;
        reached = std::any_of(found->second.begin(), found->second.end(), [&](const Pose2& p) {
          return std::hypot(p.x - pose.x, p.y - pose.y) <= options.cluster_m &&
                 std::abs(WrapAngle(p.yaw - pose.yaw)) <= DegToRad(0.5 * options.same_pose_deg);
        });
      }
    }
    if (!reached) continue;
    next.push_back(pose);
    cluster_tracked[set.cluster_of[a]] = true;
  }
  return next;
}

}  // namespace

std::string AmbiguityOracleOptions::Validate() const {
  std::string v;
  const std::string p = "AmbiguityOracleOptions";
  RequireFinite(v, cell_m > 0.0, p, "cell_m", cell_m, "> 0 (metres)");
  RequireFinite(v, bearing_tolerance_deg > 0.0, p, "bearing_tolerance_deg", bearing_tolerance_deg,
                "> 0 (degrees)");
  RequireFinite(v, same_pose_m > 0.0, p, "same_pose_m", same_pose_m, "> 0 (metres)");
  RequireFinite(v, same_pose_deg > 0.0, p, "same_pose_deg", same_pose_deg, "> 0 (degrees)");
  RequireFinite(v, cluster_m > 0.0, p, "cluster_m", cluster_m, "> 0 (metres)");
  return v;
}

AmbiguityOracle::AmbiguityOracle(const ObjectMap& map, std::vector<Eigen::Vector2d> free_cells,
                                 VisibilityFn visible, const AmbiguityOracleOptions& options)
    : map_(map), cells_(std::move(free_cells)), visible_(std::move(visible)), options_(options) {
  ThrowIfInvalid(options.Validate() + map.Validate());
  if (map.landmarks.empty()) {
    throw InputError("AmbiguityOracle: the map has no landmark; expected at least one");
  }
  if (cells_.empty()) throw InputError("AmbiguityOracle: no free floor cell");
  if (!visible_) throw InputError("AmbiguityOracle: no visibility function");
  views_.resize(cells_.size());
  for (size_t c = 0; c < cells_.size(); ++c) {
    for (size_t i = 0; i < map_.landmarks.size(); ++i) {
      const Landmark& l = map_.landmarks[i];
      if (!visible_(cells_[c], l)) continue;
      const Eigen::Vector2d d = l.xyz_world.head<2>() - cells_[c];
      views_[c].landmarks.push_back(static_cast<int>(i));
      views_[c].world_bearing_rad.push_back(std::atan2(d.y(), d.x()));
      views_[c].nearest_m = std::min(views_[c].nearest_m, d.norm());
    }
  }
}

PerfectObservation AmbiguityOracle::Observe(const Pose2& pose) const {
  PerfectObservation o;
  const Eigen::Vector2d at(pose.x, pose.y);
  for (const Landmark& l : map_.landmarks) {
    if (visible_(at, l)) {
      o.sightings.push_back({l.class_id, pose.BearingTo(l.xyz_world.head<2>()),
                             static_cast<int>(&l - map_.landmarks.data())});
    }
  }
  return Sorted(std::move(o));
}

bool AmbiguityOracle::Matches(const PerfectObservation& a, const PerfectObservation& b) const {
  return MatchResidual(a, b) <= DegToRad(options_.bearing_tolerance_deg);
}

bool AmbiguityOracle::BestHeading(size_t cell, const PerfectObservation& truth, Pose2& alias,
                                  double& residual) const {
  const CellView& view = views_[cell];
  alias = {cells_[cell].x(), cells_[cell].y(), alias.yaw};
  if (view.landmarks.size() != truth.sightings.size()) return false;
  if (truth.sightings.empty()) {  // nothing to see here or there: any heading.
    residual = 0.0;
    return true;
  }
  // The cell centre may lie up to half a cell diagonal from the alias: its bearings may be off
  // by that much seen from the nearest landmark. Candidates within that are refined.
  const double tolerance = DegToRad(options_.bearing_tolerance_deg);
  const double loose = tolerance + std::atan2(0.75 * options_.cell_m, view.nearest_m);
  // Candidate headings line one landmark of the truth's first class up with each of the cell's.
  const PerfectObservation::Sighting& anchor = truth.sightings.front();
  double best = kInf, best_theta = 0.0;
  std::vector<int> best_pairing;
  PerfectObservation best_seen;
  for (size_t j = 0; j < view.landmarks.size(); ++j) {
    const Landmark& lj = map_.landmarks[view.landmarks[j]];
    if (lj.class_id != anchor.class_id) continue;
    const double theta = WrapAngle(view.world_bearing_rad[j] - anchor.bearing_rad);
    PerfectObservation seen;
    for (size_t k = 0; k < view.landmarks.size(); ++k) {
      seen.sightings.push_back({map_.landmarks[view.landmarks[k]].class_id,
                                WrapAngle(view.world_bearing_rad[k] - theta), view.landmarks[k]});
    }
    seen = Sorted(std::move(seen));
    std::vector<int> pairing;
    const double r = MatchResidual(truth, seen, &pairing);
    if (r < best) best = r, best_theta = theta, best_pairing = pairing, best_seen = seen;
  }
  if (best > loose) return false;
  alias.yaw = best_theta;
  residual = best;
  // Refine to the pose the paired bearings agree on; it must stay within a cell of the centre.
  std::vector<double> bearings;
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < truth.sightings.size(); ++i) {
    bearings.push_back(truth.sightings[i].bearing_rad);
    points.push_back(
        map_.landmarks[best_seen.sightings[best_pairing[i]].landmark].xyz_world.head<2>());
  }
  Pose2 refined = alias;
  const double r = Refine(bearings, points, refined);
  if (r <= tolerance && std::hypot(refined.x - alias.x, refined.y - alias.y) <= options_.cell_m) {
    alias = refined;
    residual = r;
    return true;
  }
  return best <= tolerance;
}

AliasSet AmbiguityOracle::Aliases(const Pose2& truth) const {
  const PerfectObservation observed = Observe(truth);
  AliasSet set;
  std::vector<double> residuals;
  for (size_t c = 0; c < cells_.size(); ++c) {
    Pose2 alias{0.0, 0.0, truth.yaw};
    double residual = 0.0;
    if (!BestHeading(c, observed, alias, residual)) continue;
    set.aliases.push_back(alias);
    residuals.push_back(residual);
    set.spread_m = std::max(set.spread_m, std::hypot(alias.x - truth.x, alias.y - truth.y));
  }
  // Clusters: connected components of aliases within cluster_m and same_pose_deg, found through
  // the grid (each alias looks at the cells within cluster_m of its own).
  std::unordered_map<std::int64_t, std::vector<int>> by_cell;
  for (size_t a = 0; a < set.aliases.size(); ++a) {
    by_cell[CellKey({set.aliases[a].x, set.aliases[a].y}, options_.cell_m)].push_back(
        static_cast<int>(a));
  }
  const int reach = static_cast<int>(std::ceil(options_.cluster_m / options_.cell_m));
  std::vector<int> cluster(set.aliases.size(), -1);
  int clusters = 0;
  for (size_t seed = 0; seed < set.aliases.size(); ++seed) {
    if (cluster[seed] >= 0) continue;
    int best = static_cast<int>(seed);
    bool holds_truth = false;
    std::vector<int> stack = {static_cast<int>(seed)};
    cluster[seed] = clusters;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      const Pose2& p = set.aliases[a];
      if (residuals[a] < residuals[best]) best = a;
      holds_truth = holds_truth || SamePose(p, truth, options_);
      const std::int64_t ix = std::llround(p.x / options_.cell_m);
      const std::int64_t iy = std::llround(p.y / options_.cell_m);
      for (std::int64_t dx = -reach; dx <= reach; ++dx) {
        for (std::int64_t dy = -reach; dy <= reach; ++dy) {
          const auto found = by_cell.find(Key(ix + dx, iy + dy));
          if (found == by_cell.end()) continue;
          for (int b : found->second) {
            const Pose2& q = set.aliases[b];
            if (cluster[b] >= 0 || std::hypot(p.x - q.x, p.y - q.y) > options_.cluster_m ||
                std::abs(WrapAngle(p.yaw - q.yaw)) > DegToRad(options_.same_pose_deg)) {
              continue;
            }
            cluster[b] = clusters;
            stack.push_back(b);
          }
        }
      }
    }
    set.clusters.push_back(set.aliases[best]);
    set.holds_truth.push_back(holds_truth);
    if (!holds_truth) ++set.far_clusters;
    ++clusters;
  }
  set.cluster_of = std::move(cluster);
  return set;
}

PathAmbiguitySummary AmbiguityOracle::AlongPath(const std::vector<Pose2>& path) const {
  PathAmbiguitySummary summary;
  std::vector<PerfectObservation> observed;
  // Free cells by grid index: a moved pose is on the free floor when a free cell centre lies
  // within cell_m of it.
  std::unordered_map<std::int64_t, std::vector<int>> free;
  for (size_t c = 0; c < cells_.size(); ++c) {
    free[CellKey(cells_[c], options_.cell_m)].push_back(static_cast<int>(c));
  }
  const auto on_floor = [&](const Pose2& p) {
    const std::int64_t ix = std::llround(p.x / options_.cell_m);
    const std::int64_t iy = std::llround(p.y / options_.cell_m);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto found = free.find(Key(ix + dx, iy + dy));
        if (found == free.end()) continue;
        for (int c : found->second) {
          if (std::hypot(cells_[c].x() - p.x, cells_[c].y() - p.y) <= options_.cell_m) return true;
        }
      }
    }
    return false;
  };
  // Every far alias of each step (not only the clusters' representatives): an elongated
  // cluster's representative can lie over a metre from the pose a moved one lands near.
  std::vector<std::vector<Pose2>> far_poses;
  // Per step, the far aliases a track reaches: a chain of far aliases, one per step from the
  // first, each within cluster_m and half of same_pose_deg of the previous one moved by the
  // true motion between them. Unlike the rigid motion of the whole path, a track re-anchors at
  // every step, so an alias's loose heading does not swing poses far back off their twins.
  std::vector<Pose2> tracked;
  for (size_t k = 0; k < path.size(); ++k) {
    observed.push_back(Observe(path[k]));
    const AliasSet set = Aliases(path[k]);
    std::vector<int> far;  // indices into set.aliases.
    for (size_t a = 0; a < set.aliases.size(); ++a) {
      if (!set.holds_truth[set.cluster_of[a]]) far.push_back(static_cast<int>(a));
    }
    far_poses.emplace_back();
    for (int a : far) far_poses.back().push_back(set.aliases[a]);
    std::vector<bool> cluster_tracked(set.clusters.size(), k == 0);
    std::vector<Pose2> next;
    if (k == 0) {
      next = far_poses.back();
    } else {
      next = Track(tracked, path[k - 1].Inverse() * path[k], set, far, options_, cluster_tracked);
    }
    tracked = std::move(next);

    PathAmbiguity step;
    step.single_frame_far_clusters = set.far_clusters;
    step.spread_m = set.spread_m;
    for (size_t c = 0; c < set.clusters.size(); ++c) {
      if (set.holds_truth[c]) continue;
      const Pose2& alias = set.clusters[c];
      step.far_aliases.push_back(alias);
      // The rigid motion taking the truth to the alias, applied to the whole path so far; or a
      // track reaching the cluster.
      bool consistent = cluster_tracked[c];
      const Pose2 motion = alias * path[k].Inverse();
      for (size_t j = 0; j < k && !consistent; ++j) {
        const Pose2 moved = motion * path[j];
        // A moved pose near one of step j's own far aliases (the same-pose tolerance) counts as
        // matching too: the refinement's residual heading swings far-back poses a little.
        const std::vector<Pose2>& earlier = far_poses[j];
        const bool matches = (on_floor(moved) && Matches(Observe(moved), observed[j])) ||
                             std::any_of(earlier.begin(), earlier.end(), [&](const Pose2& a) {
                               return SamePose(a, moved, options_);
                             });
        if (!matches) break;
        if (j + 1 == k) consistent = true;
      }
      if (consistent) {
        ++step.history_far_clusters;
        step.history_aliases.push_back(alias);
      }
    }
    summary.steps.push_back(step);
  }
  int ambiguous = 0;
  for (const PathAmbiguity& s : summary.steps) ambiguous += s.single_frame_far_clusters > 0;
  summary.ambiguous_fraction =
      summary.steps.empty() ? 0.0 : static_cast<double>(ambiguous) / summary.steps.size();
  int at = static_cast<int>(summary.steps.size());
  while (at > 0 && summary.steps[at - 1].history_far_clusters == 0) --at;
  summary.disambiguated_at = at;
  return summary;
}

}  // namespace semloc::stress
