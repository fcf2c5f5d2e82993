#include "core/laser_model.h"

#include <cmath>
#include <sstream>

#include "core/angles.h"

namespace semloc {
namespace {

// Absorbs rounding in counts such as 270 deg / 0.25 deg, which should give exactly 1080.
constexpr double kCountSlack = 1e-9;

bool Finite(double value) { return std::isfinite(value); }

void CheckProbability(std::ostringstream& out, const std::string& name, double value) {
  if (!(value >= 0.0 && value <= 1.0)) out << name << " = " << value << ": must be in [0, 1]\n";
}

void CheckRange(std::ostringstream& out, const std::string& owner, const LaserRangeLimits& r) {
  if (!(Finite(r.min_range_m) && r.min_range_m >= 0.0)) {
    out << owner << ".min_range_m = " << r.min_range_m << ": must be >= 0\n";
  }
  if (!(Finite(r.max_range_m) && r.max_range_m > r.min_range_m)) {
    out << owner << ".max_range_m = " << r.max_range_m << ": must be finite and > min_range_m ("
        << r.min_range_m << ")\n";
  }
}

// LaserNoise's violations as members of `owner` ("PlanarLaserModel.noise.range_sigma_m ...").
std::string NoiseViolations(const std::string& owner, const LaserNoise& noise) {
  const std::string own_prefix = "LaserNoise.";
  std::istringstream in(noise.Validate());
  std::string line;
  std::string result;
  while (std::getline(in, line)) {
    if (line.rfind(own_prefix, 0) == 0) line = line.substr(own_prefix.size());
    if (!line.empty()) result += owner + ".noise." + line + "\n";
  }
  return result;
}

void CheckPositive(std::ostringstream& out, const std::string& name, double value) {
  if (!(Finite(value) && value > 0.0)) out << name << " = " << value << ": must be > 0\n";
}

void CheckHeight(std::ostringstream& out, const std::string& owner, double mount_height_m) {
  if (!Finite(mount_height_m)) {
    out << owner << ".mount_height_m = " << mount_height_m << ": must be finite\n";
  }
}

}  // namespace

bool LaserNoise::IsZero() const {
  return range_sigma_m == 0.0 && dropout_probability == 0.0 && max_range_probability == 0.0 &&
         angular_jitter_sigma == 0.0;
}

std::string LaserNoise::Validate() const {
  std::ostringstream out;
  if (!(Finite(range_sigma_m) && range_sigma_m >= 0.0)) {
    out << "LaserNoise.range_sigma_m = " << range_sigma_m << ": must be >= 0\n";
  }
  CheckProbability(out, "LaserNoise.dropout_probability", dropout_probability);
  CheckProbability(out, "LaserNoise.max_range_probability", max_range_probability);
  if (dropout_probability + max_range_probability > 1.0) {
    out << "LaserNoise.dropout_probability + max_range_probability = "
        << dropout_probability + max_range_probability << ": must be <= 1\n";
  }
  if (!(Finite(angular_jitter_sigma) && angular_jitter_sigma >= 0.0)) {
    out << "LaserNoise.angular_jitter_deg = " << RadToDeg(angular_jitter_sigma)
        << ": must be >= 0\n";
  }
  return out.str();
}

int PlanarLaserModel::NumBeams() const {
  if (!(angular_resolution > 0.0) || !(fov > 0.0)) return 0;
  const double steps = fov / angular_resolution;
  // A full circle must not fire its first bearing twice.
  if (fov >= kTwoPi - 1e-12) return static_cast<int>(std::floor(steps + kCountSlack));
  return static_cast<int>(std::floor(steps + kCountSlack)) + 1;
}

double PlanarLaserModel::BeamBearing(int beam) const {
  return -0.5 * fov + beam * angular_resolution;
}

double PlanarLaserModel::BeamTime(int beam) const {
  return beam * angular_resolution / (kTwoPi * scan_rate_hz);
}

double PlanarLaserModel::ScanDuration() const { return BeamTime(NumBeams()); }

std::string PlanarLaserModel::Validate() const {
  std::ostringstream out;
  const std::string owner = "PlanarLaserModel";
  if (!(Finite(fov) && fov > 0.0 && fov <= kTwoPi + 1e-12)) {
    out << owner << ".fov_deg = " << RadToDeg(fov) << ": must be in (0, 360]\n";
  }
  if (!(Finite(angular_resolution) && angular_resolution > 0.0)) {
    out << owner << ".resolution_deg = " << RadToDeg(angular_resolution) << ": must be > 0\n";
  } else if (Finite(fov) && fov > 0.0 && angular_resolution > fov) {
    out << owner << ".resolution_deg = " << RadToDeg(angular_resolution) << ": must be <= fov_deg ("
        << RadToDeg(fov) << ")\n";
  }
  CheckHeight(out, owner, mount_height_m);
  CheckPositive(out, owner + ".scan_rate_hz", scan_rate_hz);
  CheckRange(out, owner, range);
  out << NoiseViolations(owner, noise);
  return out.str();
}

double SpinningLaserModel::BeamElevation(int row) const {
  if (beams <= 1) return 0.5 * (min_elevation + max_elevation);
  return max_elevation - row * (max_elevation - min_elevation) / (beams - 1);
}

double SpinningLaserModel::ColumnBearing(int column) const {
  return WrapAngle(kPi - kTwoPi * (column + 0.5) / columns);
}

double SpinningLaserModel::ColumnTime(int column) const {
  return column / (columns * rotation_rate_hz);
}

double SpinningLaserModel::ScanDuration() const { return 1.0 / rotation_rate_hz; }

std::string SpinningLaserModel::Validate() const {
  std::ostringstream out;
  const std::string owner = "SpinningLaserModel";
  if (beams <= 0) out << owner << ".beams = " << beams << ": must be > 0\n";
  if (columns <= 0) out << owner << ".columns = " << columns << ": must be > 0\n";
  const double limit = DegToRad(90.0);
  if (!(Finite(min_elevation) && min_elevation >= -limit)) {
    out << owner << ".min_elevation_deg = " << RadToDeg(min_elevation) << ": must be >= -90\n";
  }
  if (!(Finite(max_elevation) && max_elevation <= limit)) {
    out << owner << ".max_elevation_deg = " << RadToDeg(max_elevation) << ": must be <= 90\n";
  }
  if (!(min_elevation <= max_elevation)) {
    out << owner << ".min_elevation_deg = " << RadToDeg(min_elevation)
        << ": must be <= max_elevation_deg (" << RadToDeg(max_elevation) << ")\n";
  }
  CheckHeight(out, owner, mount_height_m);
  CheckPositive(out, owner + ".rotation_rate_hz", rotation_rate_hz);
  CheckRange(out, owner, range);
  out << NoiseViolations(owner, noise);
  return out.str();
}

int TiltingLaserModel::BeamsPerLine() const {
  if (!(vertical_resolution > 0.0) || !(max_elevation >= min_elevation)) return 0;
  return static_cast<int>(
             std::floor((max_elevation - min_elevation) / vertical_resolution + kCountSlack)) +
         1;
}

int TiltingLaserModel::NumLines() const {
  if (!(pan_rate > 0.0) || !(line_rate_hz > 0.0) || !(pan_max >= pan_min)) return 0;
  const double spacing = pan_rate / line_rate_hz;
  return static_cast<int>(std::floor((pan_max - pan_min) / spacing + kCountSlack)) + 1;
}

double TiltingLaserModel::BeamElevation(int row) const {
  return max_elevation - row * vertical_resolution;
}

double TiltingLaserModel::BeamTime(int line, int row) const {
  return (line + static_cast<double>(row) / BeamsPerLine()) / line_rate_hz;
}

double TiltingLaserModel::PanAt(double time) const { return pan_min + pan_rate * time; }

double TiltingLaserModel::ScanDuration() const { return NumLines() / line_rate_hz; }

std::string TiltingLaserModel::Validate() const {
  std::ostringstream out;
  const std::string owner = "TiltingLaserModel";
  if (!(Finite(vertical_resolution) && vertical_resolution > 0.0)) {
    out << owner << ".resolution_deg = " << RadToDeg(vertical_resolution) << ": must be > 0\n";
  }
  CheckPositive(out, owner + ".line_rate_hz", line_rate_hz);
  if (!(Finite(pan_rate) && pan_rate > 0.0)) {
    out << owner << ".pan_rate_deg_s = " << RadToDeg(pan_rate) << ": must be > 0\n";
  }
  if (!(Finite(pan_min) && Finite(pan_max) && pan_min <= pan_max)) {
    out << owner << ".pan_min_deg = " << RadToDeg(pan_min) << ": must be <= pan_max_deg ("
        << RadToDeg(pan_max) << ")\n";
  } else if (pan_max - pan_min >= kTwoPi) {
    out << owner << ".pan_max_deg - pan_min_deg = " << RadToDeg(pan_max - pan_min)
        << ": must be < 360\n";
  }
  const double limit = DegToRad(90.0);
  if (!(Finite(min_elevation) && min_elevation >= -limit)) {
    out << owner << ".min_elevation_deg = " << RadToDeg(min_elevation) << ": must be >= -90\n";
  }
  if (!(Finite(max_elevation) && max_elevation <= limit)) {
    out << owner << ".max_elevation_deg = " << RadToDeg(max_elevation) << ": must be <= 90\n";
  }
  if (!(min_elevation <= max_elevation)) {
    out << owner << ".min_elevation_deg = " << RadToDeg(min_elevation)
        << ": must be <= max_elevation_deg (" << RadToDeg(max_elevation) << ")\n";
  }
  CheckHeight(out, owner, mount_height_m);
  CheckRange(out, owner, range);
  out << NoiseViolations(owner, noise);
  return out.str();
}

}  // namespace semloc
