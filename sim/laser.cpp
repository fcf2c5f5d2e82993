#include "sim/laser.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <thread>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::sim {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr int kDrawsPerBeam = 5;
// Beams cast per RayCaster call: long enough for full packets, short enough to stay in cache.
constexpr int kBatch = 256;

std::uint64_t SplitMix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in (0, 1), from the top 53 bits; never 0, so log() below is finite.
double Uniform(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53; }

// Beam k's five random numbers: outputs 5k .. 5k+4 of the SplitMix64 stream seeded by `seed`.
struct BeamRandom {
  double jitter_azimuth = 0.0;    // standard normal.
  double jitter_elevation = 0.0;  // standard normal.
  double range = 0.0;             // standard normal.
  double failure = 0.5;           // uniform (0, 1).
};

BeamRandom DrawBeam(std::uint64_t seed, std::uint64_t beam) {
  std::uint64_t state = seed + kGolden * (kDrawsPerBeam * beam);
  double u[kDrawsPerBeam];
  for (double& value : u) {
    state += kGolden;
    value = Uniform(SplitMix(state));
  }
  // Box-Muller from raw bits, so values do not depend on the standard library's distributions.
  const double r1 = std::sqrt(-2.0 * std::log(u[0]));
  const double r2 = std::sqrt(-2.0 * std::log(u[2]));
  return BeamRandom{.jitter_azimuth = r1 * std::cos(kTwoPi * u[1]),
                    .jitter_elevation = r1 * std::sin(kTwoPi * u[1]),
                    .range = r2 * std::cos(kTwoPi * u[3]),
                    .failure = u[4]};
}

Eigen::Vector3d Direction(double azimuth, double elevation) {
  const double c = std::cos(elevation);
  return Eigen::Vector3d(c * std::cos(azimuth), c * std::sin(azimuth), std::sin(elevation));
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
                  .beam = [&model](int, int column) {
                    return Pattern::Beam{.azimuth = model.BeamBearing(column),
                                         .elevation = 0.0,
                                         .time = model.BeamTime(column)};
                  }};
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
                  .beam = [&model](int row, int column) {
                    return Pattern::Beam{.azimuth = model.ColumnBearing(column),
                                         .elevation = model.BeamElevation(row),
                                         .time = model.ColumnTime(column)};
                  }};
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
  const float min_range = static_cast<float>(pattern.range.min_range_m);
  const float max_range = static_cast<float>(pattern.range.max_range_m);
  const float no_return_range =
      noise.no_return_as_max_range ? max_range : std::numeric_limits<float>::infinity();
  const double h = pattern.mount_height_m;
  const Pose2 start_inverse = start.Inverse();
  const bool moving = start.x != end.x || start.y != end.y || start.yaw != end.yaw;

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
        const Pattern::Beam beam = pattern.beam(row, column);
        const BeamRandom& random = randoms[i] = DrawBeam(seed, static_cast<std::uint64_t>(k));
        const Pose2 pose =
            moving && pattern.duration > 0.0
                ? InterpolatePose(start, end, std::clamp(beam.time / pattern.duration, 0.0, 1.0))
                : start;
        const Eigen::Vector3d nominal = Direction(beam.azimuth, beam.elevation);
        const Eigen::Vector3d cast_robot =
            noise.angular_jitter_sigma > 0.0
                ? Direction(beam.azimuth + noise.angular_jitter_sigma * random.jitter_azimuth,
                            beam.elevation + noise.angular_jitter_sigma * random.jitter_elevation)
                : nominal;
        const double c = std::cos(pose.yaw);
        const double s = std::sin(pose.yaw);
        rays[i].origin = Eigen::Vector3f(static_cast<float>(pose.x), static_cast<float>(pose.y),
                                         static_cast<float>(h));
        rays[i].direction = Eigen::Vector3d(c * cast_robot.x() - s * cast_robot.y(),
                                            s * cast_robot.x() + c * cast_robot.y(), cast_robot.z())
                                .cast<float>();
        rays[i].max_distance = max_range;

        // Origin and nominal direction in the scan frame (the robot at the start).
        LaserPoint& point = scan.points[static_cast<std::size_t>(k)];
        const Eigen::Vector2d origin_xy = start_inverse.TransformPoint({pose.x, pose.y});
        point.origin = Eigen::Vector3f(static_cast<float>(origin_xy.x()),
                                       static_cast<float>(origin_xy.y()), static_cast<float>(h));
        const double turn = AngleDifference(pose.yaw, start.yaw);
        const double ct = std::cos(turn);
        const double st = std::sin(turn);
        point.direction = Eigen::Vector3d(ct * nominal.x() - st * nominal.y(),
                                          st * nominal.x() + ct * nominal.y(), nominal.z())
                              .cast<float>();
        point.time = static_cast<float>(beam.time);
      }
      caster_->Cast(std::span<const Ray>(rays, count), std::span<RayHit>(hits, count));
      for (int i = 0; i < count; ++i) {
        const int k = batch + i;
        LaserPoint& point = scan.points[static_cast<std::size_t>(k)];
        const RayHit& hit = hits[i];
        point.true_range = hit.distance;
        point.instance_id = 0;
        point.class_id = 0;
        if (hit.IsHit()) {
          point.instance_id = ids_[static_cast<std::size_t>(hit.instance_index)].first;
          point.class_id = ids_[static_cast<std::size_t>(hit.instance_index)].second;
        }
        if (!hit.IsHit() || hit.distance < min_range) {
          point.status = LaserReturn::kNoHit;
          point.range = no_return_range;
        } else {
          const BeamRandom& random = randoms[i];
          if (random.failure < noise.dropout_probability) {
            point.status = LaserReturn::kDropout;
            point.range = no_return_range;
          } else if (random.failure < noise.dropout_probability + noise.max_range_probability) {
            point.status = LaserReturn::kMaxRange;
            point.range = max_range;
          } else {
            point.status = LaserReturn::kHit;
            point.range = std::max(
                0.0f, hit.distance + static_cast<float>(noise.range_sigma_m * random.range));
          }
        }
        point.xyz = std::isfinite(point.range)
                        ? Eigen::Vector3f(point.origin + point.range * point.direction)
                        : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
      }
    }
  };

  const int threads = std::max(1, std::min(options_.num_threads, total / kBatch));
  if (threads == 1) {
    cast_range(0, total);
    return scan;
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
  return scan;
}

}  // namespace semloc::sim
