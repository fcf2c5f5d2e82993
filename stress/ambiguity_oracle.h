#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/object_map.h"
#include "core/pose2.h"

namespace semloc::stress {

// What a perfect detector sees from a pose: every visible landmark of the map by class and
// bearing (robot frame, radians in [-pi, pi)), sorted by class and then bearing.
struct PerfectObservation {
  struct Sighting {
    int class_id = 0;
    double bearing_rad = 0.0;
    int landmark = -1;  // index into the map's landmarks.
  };
  std::vector<Sighting> sightings;
};

// Whether `landmark` can be seen from the floor position `position_world` (W, metres): the
// world's occlusion (e.g. ray casts against the scene), range limits and the like.
using VisibilityFn =
    std::function<bool(const Eigen::Vector2d& position_world, const Landmark& landmark)>;

// Options of AmbiguityOracle.
struct AmbiguityOracleOptions {
  double cell_m = 0.1;  // the floor grid's step, > 0 (the heading is solved exactly per cell).
  // Two observations match when they see the same number of landmarks of every class and the
  // landmarks pair up, class by class in bearing order, within this (degrees, > 0).
  double bearing_tolerance_deg = 2.0;
  // An alias within these of the true pose is the truth itself (grid cells around it match
  // too); farther ones make the world ambiguous. > 0.
  double same_pose_m = 1.0;
  double same_pose_deg = 10.0;
  // Aliases within this of each other (and same_pose_deg) form one cluster; > 0.
  double cluster_m = 0.5;

  // Every violated constraint, one per line ("AmbiguityOracleOptions.cell_m = 0: must be > 0"),
  // or "".
  std::string Validate() const;
};

// The aliases of one true pose.
struct AliasSet {
  // Per free cell whose neighbourhood holds a pose with a matching observation: that pose
  // (the cell centre with its best heading, refined to where the bearings agree).
  std::vector<Pose2> aliases;
  // Clusters of aliases (within cluster_m and same_pose_deg of a cluster member), the one
  // holding the truth included when it matched; each cluster's representative is its alias of
  // least bearing residual.
  std::vector<Pose2> clusters;
  std::vector<int> cluster_of;    // per alias, its cluster's index.
  std::vector<bool> holds_truth;  // per cluster: a member within same_pose_* of the truth.
  int far_clusters = 0;           // clusters that do not hold the truth.
  double spread_m = 0.0;          // largest distance of an alias from the truth.
  bool ambiguous() const { return far_clusters > 0; }
};

// One step of a trajectory's ambiguity (AmbiguityOracle::AlongPath).
struct PathAmbiguity {
  int single_frame_far_clusters = 0;  // this frame alone: AliasSet::far_clusters.
  // Far clusters the path so far cannot rule out (AmbiguityOracle::AlongPath): the world still
  // cannot tell them from the truth.
  int history_far_clusters = 0;
  std::vector<Pose2> far_aliases;      // the far clusters' representatives, this frame alone.
  std::vector<Pose2> history_aliases;  // those of them consistent with the history.
  double spread_m = 0.0;               // AliasSet::spread_m.
};

struct PathAmbiguitySummary {
  std::vector<PathAmbiguity> steps;
  double ambiguous_fraction = 0.0;  // share of steps with single_frame_far_clusters > 0.
  // The first step from which history_far_clusters stays 0 to the end (steps.size() if never;
  // 0 if never ambiguous).
  int disambiguated_at = 0;
};

// The ambiguity oracle: which poses of the free floor a perfect detector could not tell from a
// given true pose. The floor's free cells and each cell's visible landmarks (with their world
// bearings) are tabulated once; an alias search then compares the true observation with every
// cell's, at the heading that lines the two up. Hand-written: no library computes observation
// aliases of a semantic map.
class AmbiguityOracle {
 public:
  // `free_cells`: floor cell centres where the robot may stand (W, metres), e.g. from the
  // scene's free space on a cell_m grid. Throws InputError for invalid options, an invalid or
  // empty map, or no free cell.
  AmbiguityOracle(const ObjectMap& map, std::vector<Eigen::Vector2d> free_cells,
                  VisibilityFn visible, const AmbiguityOracleOptions& options = {});

  // The perfect observation at `pose` (any pose, not only grid cells).
  PerfectObservation Observe(const Pose2& pose) const;
  // Whether two observations match (same classes and counts, bearings within the tolerance).
  bool Matches(const PerfectObservation& a, const PerfectObservation& b) const;
  // Every free cell's best matching pose for the observation at `truth`, clustered.
  AliasSet Aliases(const Pose2& truth) const;
  // Along a true path: per step, single-frame and history-consistent far aliases.
  PathAmbiguitySummary AlongPath(const std::vector<Pose2>& path) const;

  const std::vector<Eigen::Vector2d>& free_cells() const { return cells_; }

 private:
  struct CellView {
    std::vector<int> landmarks;             // visible landmarks (map indices), ...
    std::vector<double> world_bearing_rad;  // ... their bearings in W.
    double nearest_m = 1e9;                 // distance to the nearest of them.
  };
  // The pose near free cell `cell` whose observation best matches `truth` (the heading lined
  // up, then refined by Gauss-Newton on the bearings), if it matches; its residual.
  bool BestHeading(size_t cell, const PerfectObservation& truth, Pose2& alias,
                   double& residual) const;

  ObjectMap map_;
  std::vector<Eigen::Vector2d> cells_;
  std::vector<CellView> views_;
  VisibilityFn visible_;
  AmbiguityOracleOptions options_;
};

}  // namespace semloc::stress
