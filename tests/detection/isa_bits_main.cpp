// Prints a 64-bit FNV-1a hash of every bit the soft detector returns (2D heatmaps, HOGE and HQC
// maps, 1D heatmaps) for fixed random panoramas and templates. tests/detection/CMakeLists.txt
// builds it once against the shipped library (hot loops picked at load time) and once per
// instruction set with the loops compiled for that set only; tests/support/isa_bits_compare.cmake
// checks that all give the same hash. Exits 77 (skipped) when the CPU lacks the binary's
// instruction set.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "detection/reference/random_images.h"
#include "detection/soft_detector.h"
#include "tests/support/isa_level.h"

namespace semloc::detection {
namespace {

struct Fnv {
  std::uint64_t hash = 14695981039346656037ull;
  void Add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  }
};

void AddDetection(const SoftDetection& d, Fnv& fnv) {
  for (const ClassHeatmaps& c : d.classes) {
    for (const ImageF32* im : {&c.heatmap, &c.hoge, &c.hqc})
      fnv.Add(im->data.data(), im->data.size() * sizeof(float));
    fnv.Add(c.bearing.values.data(), c.bearing.values.size() * sizeof(double));
  }
}

int Main() {
  if (!test_support::CpuRunsIsaLevel()) return 77;
  PanoramaCamera camera;
  camera.width = 512;
  camera.height = 128;
  const ImageRgb8 panorama = reference::RandomImage(camera.width, camera.height, 5, 7);
  std::vector<SoftTemplate> templates = {{"a", 1, reference::RandomImage(24, 32, 4, 8)},
                                         {"b", 2, reference::RandomImage(16, 16, 3, 9)}};
  // A masked template (an ellipse) with a band of its own.
  templates[1].mask = ImageRgb8(16, 16, 1);
  for (int v = 0; v < 16; ++v)
    for (int u = 0; u < 16; ++u)
      templates[1].mask.at(u, v, 0) =
          (u - 7.5) * (u - 7.5) / 64.0 + (v - 7.5) * (v - 7.5) / 40.0 < 1;
  templates[1].band = ElevationBand{-0.2, 0.3};
  Fnv fnv;
  for (double sigma : {1.0, 1.5}) {
    SoftDetectorOptions options;
    options.sigma_px = sigma;
    options.min_mask_coverage = 0.75;
    AddDetection(SoftDetector(options, templates, camera).Detect(panorama), fnv);
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(fnv.hash));
  return 0;
}

}  // namespace
}  // namespace semloc::detection

int main() { return semloc::detection::Main(); }
