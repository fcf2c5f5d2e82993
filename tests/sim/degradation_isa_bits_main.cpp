// Prints a 64-bit FNV-1a hash of the bytes the image degradations (sim/degradation.h) make of
// fixed random panoramas under models that use every stage. tests/sim/CMakeLists.txt builds it
// once against the shipped library (loops picked at load time) and once per instruction set with
// the loops compiled for that set only; tests/support/isa_bits_compare.cmake checks that all
// give the same hash. Exits 77 (skipped) when the CPU lacks the binary's instruction set.
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "core/degradation_model.h"
#include "core/panorama.h"
#include "sim/degradation.h"
#include "tests/support/isa_level.h"

namespace semloc::sim {
namespace {

// Uniform levels and ranges in [0.5, 20) m with some at infinity, from the raw generator output
// (std:: distributions differ between standard libraries).
Panorama RandomPanorama(int width, int height, std::uint64_t seed) {
  Panorama panorama;
  panorama.camera.width = width;
  panorama.camera.height = height;
  panorama.rgb = ImageRgb8(width, height, 3, 0);
  panorama.range = ImageF32(width, height, 1, 0.0f);
  std::mt19937_64 rng(seed);
  for (std::uint8_t& value : panorama.rgb.data) value = static_cast<std::uint8_t>(rng() >> 56);
  for (float& value : panorama.range.data) {
    const std::uint64_t bits = rng();
    value = (bits & 15) == 0 ? HUGE_VALF : 0.5f + 19.5f * static_cast<float>(bits >> 40) * 0x1p-24f;
  }
  return panorama;
}

std::vector<DegradationModel> Models() {
  DegradationModel station;
  station.exposure_time_s = 0.01;
  station.gaussian_sigma = 2.0;
  station.shot_noise_scale = 0.2;
  station.lighting_variation = 0.06;
  station.lighting_cycles = 2;
  DegradationModel everything = station;
  everything.exposure_time_s = 0.05;
  everything.exposure_ev = 0.7;
  everything.gamma = 0.8;
  everything.downsample_factor = 1.7;
  DegradationModel dark = station;
  dark.exposure_gain = 0.3;
  dark.gamma = 1.4;
  return {station, everything, dark};
}

struct Fnv {
  std::uint64_t hash = 14695981039346656037ull;
  void Add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  }
};

int Main() {
  if (!test_support::CpuRunsIsaLevel()) return 77;
  Fnv fnv;
  std::mt19937_64 rng(11);
  // Odd sizes exercise the vector loops' remainders; the motions cover turning alone, driving
  // alone and both.
  const std::vector<CameraMotion> motions = {
      {.linear_speed = 1.2, .motion_bearing = 0.3, .angular_speed = 0.4},
      {.linear_speed = 0.0, .motion_bearing = 0.0, .angular_speed = -0.8},
      {.linear_speed = 2.0, .motion_bearing = -1.0, .angular_speed = 0.0}};
  int index = 0;
  for (const DegradationModel& model : Models()) {
    for (const CameraMotion& motion : motions) {
      Panorama panorama = RandomPanorama(333 + 64 * index, 77, 100 + index);
      ApplyDegradations(model, motion, rng, panorama);
      fnv.Add(panorama.rgb.data.data(), panorama.rgb.data.size());
      ++index;
    }
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(fnv.hash));
  return 0;
}

}  // namespace
}  // namespace semloc::sim

int main() { return semloc::sim::Main(); }
