// Prints a 64-bit FNV-1a hash of the bits the patch correlation (multimodal/internal/
// correlation.h) gives for fixed random images and kernels of the dictionary's sizes, on rows
// wide enough for its 64-column blocks, its 8-column blocks and its scalar path.
// tests/multimodal/CMakeLists.txt builds it once against the shipped library and once per
// instruction set; tests/support/isa_bits_compare.cmake checks that all give the same hash.
// Exits 77 (skipped) when the CPU lacks the binary's instruction set.
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "multimodal/internal/correlation.h"
#include "tests/support/isa_level.h"

namespace {

// Uniform floats in [0, 255) from the raw generator output (std:: distributions differ between
// standard libraries).
std::vector<float> Random(std::size_t n, std::mt19937_64& rng, float scale) {
  std::vector<float> values(n);
  for (float& v : values) v = scale * static_cast<float>(rng() >> 40) * 0x1p-24f;
  return values;
}

int Main() {
  if (!semloc::test_support::CpuRunsIsaLevel()) return 77;
  std::mt19937_64 rng(5);
  std::uint64_t hash = 14695981039346656037ull;
  const int sizes[][2] = {{4, 4}, {7, 12}, {16, 16}, {11, 5}};
  const int widths[] = {5, 37, 70, 203};
  for (const auto& size : sizes) {
    for (const int out_w : widths) {
      const int kernel_w = size[0], kernel_h = size[1], out_h = 9;
      const int source_w = out_w + kernel_w - 1 + 3;  // a stride wider than the rows.
      const std::vector<float> source =
          Random(static_cast<std::size_t>(source_w) * (out_h + kernel_h - 1), rng, 255.0f);
      std::vector<float> kernel = Random(static_cast<std::size_t>(kernel_w) * kernel_h, rng, 2.0f);
      for (float& k : kernel) k -= 1.0f;
      std::vector<float> out(static_cast<std::size_t>(out_w) * out_h);
      semloc::multimodal::internal::Correlate(source.data(), source_w, kernel.data(), kernel_w,
                                              kernel_h, out_w, out_h, out.data(), out_w);
      const auto* p = reinterpret_cast<const unsigned char*>(out.data());
      for (std::size_t i = 0; i < out.size() * sizeof(float); ++i) {
        hash = (hash ^ p[i]) * 1099511628211ull;
      }
    }
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(hash));
  return 0;
}

}  // namespace

int main() { return Main(); }
