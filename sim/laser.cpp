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
  const float min_range = static_cast<float>(pattern.range.min_range_m);
  const float max_range = static_cast<float>(pattern.range.max_range_m);
  const float no_return_range =
      noise.no_return_as_max_range ? max_range : std::numeric_limits<float>::infinity();
  const double h = pattern.mount_height_m;
  const Pose2 start_inverse = start.Inverse();
  const bool moving =
      (start.x != end.x || start.y != end.y || start.yaw != end.yaw) && pattern.duration > 0.0;
  const double start_cos = std::cos(start.yaw);
  const double start_sin = std::sin(start.yaw);

  struct Angle {
    double radians = 0.0;
    double cos = 1.0;
    double sin = 0.0;
  };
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
        const BeamRandom& random = randoms[i] =
            DrawBeam(seed, static_cast<std::uint64_t>(k), noise);
        const Eigen::Vector3d cast_robot =
            noise.angular_jitter_sigma > 0.0
                ? Direction(beam.azimuth + noise.angular_jitter_sigma * random.jitter_azimuth,
                            beam.elevation + noise.angular_jitter_sigma * random.jitter_elevation)
                : nominal;
        LaserPoint& point = scan.points[static_cast<std::size_t>(k)];
        // The robot's pose when this beam fires; origin and nominal direction go into the scan
        // frame (the robot at the start), where a still robot needs no transform.
        Pose2 pose = start;
        double c = start_cos;
        double s = start_sin;
        if (moving) {
          pose = InterpolatePose(start, end, std::clamp(beam.time / pattern.duration, 0.0, 1.0));
          c = std::cos(pose.yaw);
          s = std::sin(pose.yaw);
          const Eigen::Vector2d origin_xy = start_inverse.TransformPoint({pose.x, pose.y});
          point.origin = Eigen::Vector3f(static_cast<float>(origin_xy.x()),
                                         static_cast<float>(origin_xy.y()), static_cast<float>(h));
          const double turn = AngleDifference(pose.yaw, start.yaw);
          const double ct = std::cos(turn);
          const double st = std::sin(turn);
          point.direction = Eigen::Vector3d(ct * nominal.x() - st * nominal.y(),
                                            st * nominal.x() + ct * nominal.y(), nominal.z())
                                .cast<float>();
        } else {
          point.origin = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(h));
          point.direction = nominal.cast<float>();
        }
        rays[i].origin = Eigen::Vector3f(static_cast<float>(pose.x), static_cast<float>(pose.y),
                                         static_cast<float>(h));
        rays[i].direction = Eigen::Vector3d(c * cast_robot.x() - s * cast_robot.y(),
                                            s * cast_robot.x() + c * cast_robot.y(), cast_robot.z())
                                .cast<float>();
        rays[i].max_distance = max_range;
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

  // Starting a thread costs tens of microseconds: a 1080-beam scan is faster on one.
  const int threads = std::max(1, std::min(options_.num_threads, total / kMinBeamsPerThread));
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
