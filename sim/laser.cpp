#include "sim/laser.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <thread>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"

namespace semloc::sim {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr int kDrawsPerBeam = 5;
// Beams cast per RayCaster call: long enough for full packets, short enough to stay in cache.
constexpr int kBatch = 256;
constexpr int kMinBeamsPerThread = 8192;

// Uniform in (0, 1), from the top 53 bits; never 0, so log() below is finite.
double Uniform(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53; }

// Beam k's five random numbers: outputs 5k .. 5k+4 of the SplitMix64 stream seeded by `seed`.
struct BeamRandom {
  double jitter_azimuth = 0.0;    // standard normal.
  double jitter_elevation = 0.0;  // standard normal.
  double range = 0.0;             // standard normal.
  double failure = 0.5;           // uniform (0, 1).
};

// Only the values `noise` uses are computed (the stream positions stay fixed, so enabling one
// noise never changes the draws of another).
BeamRandom DrawBeam(std::uint64_t seed, std::uint64_t beam, const LaserNoise& noise) {
  BeamRandom random;
  const std::uint64_t base = seed + kGolden * (kDrawsPerBeam * beam);
  const auto u = [base](int i) {
    // Output i of the SplitMix64 sequence starting at `base` (its state after i increments).
    return Uniform(SplitMix64(base + kGolden * static_cast<std::uint64_t>(i)));
  };
  // Box-Muller from raw bits, so values do not depend on the standard library's distributions.
  if (noise.angular_jitter_sigma > 0.0) {
    const double r = std::sqrt(-2.0 * std::log(u(0)));
    const double phi = kTwoPi * u(1);
    random.jitter_azimuth = r * std::cos(phi);
    random.jitter_elevation = r * std::sin(phi);
  }
  if (noise.range_sigma_m > 0.0) {
    random.range = std::sqrt(-2.0 * std::log(u(2))) * std::cos(kTwoPi * u(3));
  }
  if (noise.dropout_probability > 0.0 || noise.max_range_probability > 0.0) {
    random.failure = u(4);
  }
  return random;
}

Eigen::Vector3d Direction(double azimuth, double elevation) {
  const double c = std::cos(elevation);
  return Eigen::Vector3d(c * std::cos(azimuth), c * std::sin(azimuth), std::sin(elevation));
}

// An angle with its cosine and sine, for the per-row and per-column direction tables.
struct Angle {
  double radians = 0.0;
  double cos = 1.0;
  double sin = 0.0;
};

// The robot's motion over one scan, and where the laser sits on it.
struct ScanMotion {
  ScanMotion(const Pose2& start_pose, const Pose2& end_pose, double duration_s, double height_m)
      : start(start_pose),
        end(end_pose),
        start_inverse(start_pose.Inverse()),
        duration(duration_s),
        h(height_m),
        moving((start_pose.x != end_pose.x || start_pose.y != end_pose.y ||
                start_pose.yaw != end_pose.yaw) &&
               duration_s > 0.0),
        start_cos(std::cos(start_pose.yaw)),
        start_sin(std::sin(start_pose.yaw)) {}

  Pose2 start;
  Pose2 end;
  Pose2 start_inverse;
  double duration = 0.0;  // seconds.
  double h = 0.0;         // mount height, metres.
  bool moving = false;
  double start_cos = 1.0;
  double start_sin = 0.0;
};

// What a beam without a usable return, and the range limits, report.
struct ReturnRanges {
  ReturnRanges(const LaserRangeLimits& range, const LaserNoise& noise)
      : min(static_cast<float>(range.min_range_m)),
        max(static_cast<float>(range.max_range_m)),
        no_return(noise.no_return_as_max_range ? max : std::numeric_limits<float>::infinity()) {}

  float min;
  float max;
  float no_return;
};

// Sets up the ray of a beam fired `time` seconds into the scan towards `azimuth`, `elevation`
// (robot frame at its firing time; `nominal` is their unit vector): the world ray, jittered by
// `random`, and the point's origin, nominal direction and time in the scan frame (the robot at
// the start), where a still robot needs no transform.
void AimBeam(const ScanMotion& motion, double azimuth, double elevation, double time,
             const Eigen::Vector3d& nominal, const LaserNoise& noise, const BeamRandom& random,
             float max_range, LaserPoint& point, Ray& ray) {
  const Eigen::Vector3d cast_robot =
      noise.angular_jitter_sigma > 0.0
          ? Direction(azimuth + noise.angular_jitter_sigma * random.jitter_azimuth,
                      elevation + noise.angular_jitter_sigma * random.jitter_elevation)
          : nominal;
  const double h = motion.h;
  Pose2 pose = motion.start;
  double c = motion.start_cos;
  double s = motion.start_sin;
  if (motion.moving) {
    pose = InterpolatePose(motion.start, motion.end, std::clamp(time / motion.duration, 0.0, 1.0));
    c = std::cos(pose.yaw);
    s = std::sin(pose.yaw);
    const Eigen::Vector2d origin_xy = motion.start_inverse.TransformPoint({pose.x, pose.y});
    point.origin = Eigen::Vector3f(static_cast<float>(origin_xy.x()),
                                   static_cast<float>(origin_xy.y()), static_cast<float>(h));
    const double turn = AngleDifference(pose.yaw, motion.start.yaw);
    const double ct = std::cos(turn);
    const double st = std::sin(turn);
    point.direction = Eigen::Vector3d(ct * nominal.x() - st * nominal.y(),
                                      st * nominal.x() + ct * nominal.y(), nominal.z())
                          .cast<float>();
  } else {
    point.origin = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(h));
    point.direction = nominal.cast<float>();
  }
  ray.origin = Eigen::Vector3f(static_cast<float>(pose.x), static_cast<float>(pose.y),
                               static_cast<float>(h));
  ray.direction = Eigen::Vector3d(c * cast_robot.x() - s * cast_robot.y(),
                                  s * cast_robot.x() + c * cast_robot.y(), cast_robot.z())
                      .cast<float>();
  ray.max_distance = max_range;
  point.time = static_cast<float>(time);
}

// The point a beam reports for `hit`: labels, then the return with `noise` applied (`random`
// its draws), and the position in the scan frame. `ids` maps world instances to (instance id,
// class id).
void RecordReturn(const RayHit& hit, const BeamRandom& random, const LaserNoise& noise,
                  const ReturnRanges& ranges,
                  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& ids,
                  LaserPoint& point) {
  point.true_range = hit.distance;
  point.instance_id = 0;
  point.class_id = 0;
  if (hit.IsHit()) {
    point.instance_id = ids[static_cast<std::size_t>(hit.instance_index)].first;
    point.class_id = ids[static_cast<std::size_t>(hit.instance_index)].second;
  }
  if (!hit.IsHit() || hit.distance < ranges.min) {
    point.status = LaserReturn::kNoHit;
    point.range = ranges.no_return;
  } else if (random.failure < noise.dropout_probability) {
    point.status = LaserReturn::kDropout;
    point.range = ranges.no_return;
  } else if (random.failure < noise.dropout_probability + noise.max_range_probability) {
    point.status = LaserReturn::kMaxRange;
    point.range = ranges.max;
  } else {
    point.status = LaserReturn::kHit;
    point.range =
        std::max(0.0f, hit.distance + static_cast<float>(noise.range_sigma_m * random.range));
  }
  point.xyz = std::isfinite(point.range)
                  ? Eigen::Vector3f(point.origin + point.range * point.direction)
                  : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
}

// Runs cast_range(begin, end) over [0, total) split into `threads` contiguous chunks, the first
// on the calling thread.
template <typename CastRange>
void CastSplit(int total, int threads, const CastRange& cast_range) {
  if (threads == 1) {
    cast_range(0, total);
    return;
  }
  std::vector<std::jthread> workers;
  const int chunk = (total + threads - 1) / threads;
  for (int t = 1; t < threads; ++t) {
    const int begin = std::min(total, t * chunk);
    const int end_index = std::min(total, begin + chunk);
    workers.emplace_back([&, begin, end_index] { cast_range(begin, end_index); });
  }
  cast_range(0, std::min(total, chunk));
  workers.clear();  // joins.
}

}  // namespace

// How one model fires: beam (row, column) looks at `azimuth` (robot frame at its firing time)
// and `elevation`, fired `time` seconds after the scan start.
struct LaserScanner::Pattern {
  struct Beam {
    double azimuth = 0.0;
    double elevation = 0.0;
    double time = 0.0;
  };
  int width = 0;
  int height = 0;
  double mount_height_m = 0.0;
  double duration = 0.0;
  LaserRangeLimits range;
  LaserNoise noise;
  std::function<Beam(int row, int column)> beam;
  // Azimuth and time depend on the column only, elevation on the row only (planar, spinning):
  // directions then come from per-row and per-column tables instead of trigonometry per beam.
  bool separable = false;
};

std::string LaserScannerOptions::Validate() const {
  std::ostringstream out;
  if (num_threads < 1)
    out << "LaserScannerOptions.num_threads = " << num_threads << ": must be >= 1\n";
  return out.str();
}

Pose2 InterpolatePose(const Pose2& start, const Pose2& end, double s) {
  return Pose2{.x = start.x + s * (end.x - start.x),
               .y = start.y + s * (end.y - start.y),
               .yaw = WrapAngle(start.yaw + s * AngleDifference(end.yaw, start.yaw))};
}

LaserScanner::LaserScanner(const World& world, const LaserScannerOptions& options)
    : LaserScanner(std::make_shared<RayCaster>(world), world, options) {}

LaserScanner::LaserScanner(std::shared_ptr<const RayCaster> caster, const World& world,
                           const LaserScannerOptions& options)
    : caster_(std::move(caster)), options_(options) {
  ThrowIfInvalid(options.Validate());
  for (const WorldInstance& instance : world.instances()) {
    ids_.emplace_back(static_cast<std::uint32_t>(instance.instance_id),
                      static_cast<std::uint32_t>(instance.class_id));
  }
}

LaserScan LaserScanner::Scan(const PlanarLaserModel& model, const Pose2& T_world_robot_start,
                             const Pose2& T_world_robot_end, std::mt19937_64& rng) const {
  ThrowIfInvalid(model.Validate());
  Pattern pattern{.width = model.NumBeams(),
                  .height = 1,
                  .mount_height_m = model.mount_height_m,
                  .duration = model.ScanDuration(),
                  .range = model.range,
                  .noise = model.noise,
                  .beam =
                      [&model](int, int column) {
                        return Pattern::Beam{.azimuth = model.BeamBearing(column),
                                             .elevation = 0.0,
                                             .time = model.BeamTime(column)};
                      },
                  .separable = true};
  return CastPattern(pattern, T_world_robot_start, T_world_robot_end, rng());
}

LaserScan LaserScanner::Scan(const SpinningLaserModel& model, const Pose2& T_world_robot_start,
                             const Pose2& T_world_robot_end, std::mt19937_64& rng) const {
  ThrowIfInvalid(model.Validate());
  Pattern pattern{.width = model.columns,
                  .height = model.beams,
                  .mount_height_m = model.mount_height_m,
                  .duration = model.ScanDuration(),
                  .range = model.range,
                  .noise = model.noise,
                  .beam =
                      [&model](int row, int column) {
                        return Pattern::Beam{.azimuth = model.ColumnBearing(column),
                                             .elevation = model.BeamElevation(row),
                                             .time = model.ColumnTime(column)};
                      },
                  .separable = true};
  return CastPattern(pattern, T_world_robot_start, T_world_robot_end, rng());
}

LaserScan LaserScanner::Scan(const TiltingLaserModel& model, const Pose2& T_world_robot_start,
                             const Pose2& T_world_robot_end, std::mt19937_64& rng) const {
  ThrowIfInvalid(model.Validate());
  Pattern pattern{.width = model.NumLines(),
                  .height = model.BeamsPerLine(),
                  .mount_height_m = model.mount_height_m,
                  .duration = model.ScanDuration(),
                  .range = model.range,
                  .noise = model.noise,
                  .beam = [&model](int row, int line) {
                    const double time = model.BeamTime(line, row);
                    return Pattern::Beam{.azimuth = model.PanAt(time),
                                         .elevation = model.BeamElevation(row),
                                         .time = time};
                  }};
  return CastPattern(pattern, T_world_robot_start, T_world_robot_end, rng());
}

LaserScan LaserScanner::CastPattern(const Pattern& pattern, const Pose2& start, const Pose2& end,
                                    std::uint64_t seed) const {
  LaserScan scan;
  scan.width = pattern.width;
  scan.height = pattern.height;
  const int total = pattern.width * pattern.height;
  scan.points.resize(static_cast<std::size_t>(total));

  const LaserNoise& noise = pattern.noise;
  const ReturnRanges ranges(pattern.range, noise);
  const ScanMotion motion(start, end, pattern.duration, pattern.mount_height_m);

  std::vector<Angle> column_azimuth;
  std::vector<double> column_time;
  std::vector<Angle> row_elevation;
  if (pattern.separable) {
    for (int column = 0; column < pattern.width; ++column) {
      const Pattern::Beam beam = pattern.beam(0, column);
      column_azimuth.push_back({beam.azimuth, std::cos(beam.azimuth), std::sin(beam.azimuth)});
      column_time.push_back(beam.time);
    }
    for (int row = 0; row < pattern.height; ++row) {
      const double elevation = pattern.beam(row, 0).elevation;
      row_elevation.push_back({elevation, std::cos(elevation), std::sin(elevation)});
    }
  }

  // Casts beams [begin, end_index) into scan.points. Pure per beam, so any split of the index
  // range over threads gives the same scan.
  const auto cast_range = [&](int begin, int end_index) {
    Ray rays[kBatch];
    RayHit hits[kBatch];
    BeamRandom randoms[kBatch];
    for (int batch = begin; batch < end_index; batch += kBatch) {
      const int count = std::min(kBatch, end_index - batch);
      for (int i = 0; i < count; ++i) {
        const int k = batch + i;
        const int row = k / pattern.width;
        const int column = k % pattern.width;
        Pattern::Beam beam;
        Eigen::Vector3d nominal;
        if (pattern.separable) {
          const Angle& azimuth = column_azimuth[column];
          const Angle& elevation = row_elevation[row];
          beam = {.azimuth = azimuth.radians,
                  .elevation = elevation.radians,
                  .time = column_time[column]};
          nominal = Eigen::Vector3d(elevation.cos * azimuth.cos, elevation.cos * azimuth.sin,
                                    elevation.sin);
        } else {
          beam = pattern.beam(row, column);
          nominal = Direction(beam.azimuth, beam.elevation);
        }
        randoms[i] = DrawBeam(seed, static_cast<std::uint64_t>(k), noise);
        AimBeam(motion, beam.azimuth, beam.elevation, beam.time, nominal, noise, randoms[i],
                ranges.max, scan.points[static_cast<std::size_t>(k)], rays[i]);
      }
      caster_->Cast(std::span<const Ray>(rays, count), std::span<RayHit>(hits, count));
      for (int i = 0; i < count; ++i) {
        RecordReturn(hits[i], randoms[i], noise, ranges, ids_,
                     scan.points[static_cast<std::size_t>(batch + i)]);
      }
    }
  };

  // Starting a thread costs tens of microseconds: a 1080-beam scan is faster on one.
  const int threads = std::max(1, std::min(options_.num_threads, total / kMinBeamsPerThread));
  CastSplit(total, threads, cast_range);
  return scan;
}

}  // namespace semloc::sim
