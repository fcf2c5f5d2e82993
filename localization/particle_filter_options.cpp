#include "localization/particle_filter_options.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "localization/internal/format.h"

namespace semloc::localization {
namespace {

using internal::Num;

// Collects one options struct's violations as "prefix.name = value: must be ...".
class Violations {
 public:
  explicit Violations(const std::string& prefix) : prefix_(prefix + ".") {}

  void Positive(const char* name, double value, const char* unit = "") {
    if (!(value > 0.0) || !std::isfinite(value)) Add(name, Num(value), "must be > 0", unit);
  }
  void NonNegative(const char* name, double value, const char* unit = "") {
    if (!(value >= 0.0) || !std::isfinite(value)) Add(name, Num(value), "must be >= 0", unit);
  }
  // value in [0, 1] (closed) or [0, 1) (open_above).
  void Fraction(const char* name, double value, bool open_above = false) {
    const bool valid = value >= 0.0 && (open_above ? value < 1.0 : value <= 1.0);
    if (!valid) Add(name, Num(value), open_above ? "must be in [0, 1)" : "must be in [0, 1]");
  }
  // value in (0, 1].
  void PositiveFraction(const char* name, double value) {
    if (!(value > 0.0 && value <= 1.0)) Add(name, Num(value), "must be in (0, 1]");
  }
  void Add(const char* name, const std::string& value, const std::string& rule,
           const char* unit = "") {
    out_ << prefix_ << name << " = " << value << ": " << rule << unit << "\n";
  }
  std::string str() const { return out_.str(); }

 private:
  std::string prefix_;
  std::ostringstream out_;
};

}  // namespace

std::string MotionNoiseOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.NonNegative("sigma_v_mps", sigma_v_mps, " (m/s)");
  v.NonNegative("sigma_w_radps", sigma_w_radps, " (rad/s)");
  return v.str();
}

std::string LikelihoodOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Positive("sigma", sigma, " (radians)");
  v.Positive("gain", gain);
  v.NonNegative("tempering_exponent", tempering_exponent);
  v.Positive("inner_product_floor", inner_product_floor);
  v.NonNegative("occupied_log_penalty", occupied_log_penalty);
  return v.str();
}

std::string VisibilityOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Positive("range_m", range_m, " (metres)");
  v.Positive("cell_m", cell_m, " (metres)");
  v.NonNegative("end_clearance_m", end_clearance_m, " (metres)");
  v.Positive("camera_height_m", camera_height_m, " (metres)");
  if (!std::isfinite(landmark_sight_height_m)) {
    v.Add("landmark_sight_height_m", Num(landmark_sight_height_m), "must be finite", " (metres)");
  }
  return v.str();
}

std::string ResamplingOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.PositiveFraction("ess_fraction", ess_fraction);
  return v.str();
}

std::string InjectionOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Fraction("fraction", fraction, /*open_above=*/true);
  v.Fraction("alpha_slow", alpha_slow);
  v.Fraction("alpha_fast", alpha_fast);
  if (alpha_slow > 0.0 && !(alpha_fast > alpha_slow)) {
    v.Add("alpha_fast", Num(alpha_fast), "must be > alpha_slow (" + Num(alpha_slow) + ")");
  }
  return v.str();
}

std::string SensorResetOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Fraction("share", share);
  v.Fraction("initial_share", initial_share, /*open_above=*/true);
  v.Positive("cell_m", cell_m, " (metres)");
  if (!(heading_step > 0.0 && heading_step <= 0.5 * kPi)) {
    v.Add("heading_step", Num(heading_step), "must be in (0, pi/2]", " (radians)");
  }
  if (num_modes < 1) v.Add("num_modes", std::to_string(num_modes), "must be >= 1");
  v.NonNegative("separation_m", separation_m, " (metres)");
  v.NonNegative("sigma_xy_m", sigma_xy_m, " (metres)");
  v.NonNegative("sigma_yaw", sigma_yaw, " (radians)");
  v.PositiveFraction("peak_threshold", peak_threshold);
  v.NonNegative("peak_separation", peak_separation, " (radians)");
  if (min_peaks < 2) v.Add("min_peaks", std::to_string(min_peaks), "must be >= 2");
  return v.str();
}

std::string KldSamplingOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Positive("epsilon", epsilon);
  v.Positive("z", z);
  v.Positive("bin_xy_m", bin_xy_m, " (metres)");
  v.Positive("bin_yaw", bin_yaw, " (radians)");
  if (enabled && min_particles < 1) {
    v.Add("min_particles", std::to_string(min_particles), "must be >= 1");
  }
  return v.str();
}

std::string PoseModeOptions::Validate(const std::string& prefix) const {
  Violations v(prefix);
  v.Positive("cell_m", cell_m, " (metres)");
  v.PositiveFraction("min_mass", min_mass);
  v.NonNegative("separation_m", separation_m, " (metres)");
  return v.str();
}

ResetModes ParseResetModes(const std::string& text, const std::string& key) {
  if (text == "grid") return ResetModes::kGridLocalizer;
  if (text == "likelihood") return ResetModes::kLikelihood;
  throw InputError(Problem{.key = key, .value = text, .expected = "expected grid or likelihood"});
}

std::string ParticleFilterOptions::Validate() const {
  const std::string p = "ParticleFilterOptions";
  std::string out;
  if (num_particles <= 0) {
    out += p + ".num_particles = " + std::to_string(num_particles) + ": must be > 0\n";
  } else if (num_particles > kMaxParticles) {
    out += p + ".num_particles = " + std::to_string(num_particles) +
           ": must be <= " + std::to_string(kMaxParticles) + " (about 150 bytes each)\n";
  }
  if (initial_particles > kMaxParticles) {
    out += p + ".initial_particles = " + std::to_string(initial_particles) +
           ": must be <= " + std::to_string(kMaxParticles) + "\n";
  } else if (initial_particles != 0 && initial_particles < num_particles) {
    out += p + ".initial_particles = " + std::to_string(initial_particles) +
           ": must be 0 (num_particles) or >= num_particles (" + std::to_string(num_particles) +
           ")\n";
  }
  out += motion.Validate(p + ".motion");
  out += likelihood.Validate(p + ".likelihood");
  out += visibility.Validate(p + ".visibility");
  out += resampling.Validate(p + ".resampling");
  out += injection.Validate(p + ".injection");
  out += sensor_reset.Validate(p + ".sensor_reset");
  out += kld.Validate(p + ".kld");
  if (kld.enabled && num_particles > 0 && kld.min_particles > num_particles) {
    out += p + ".kld.min_particles = " + std::to_string(kld.min_particles) +
           ": must be <= num_particles (" + std::to_string(num_particles) + ")\n";
  }
  out += modes.Validate(p + ".modes");
  return out;
}

}  // namespace semloc::localization
