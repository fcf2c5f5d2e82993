#pragma once

#include <cstdint>

namespace semloc {

// Seeds of independent random streams, derived from a run's seed. Every generator in semloc is a
// std::mt19937_64 owned by its caller and seeded through DeriveSeed, so a frame, a shard or a
// detector draws the same numbers whatever else the run does (docs/design.md, Randomness).

// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", 2014): one
// step of the generator, i.e. the golden-ratio increment followed by the finaliser. A bijection
// on 64-bit words whose outputs for consecutive inputs are statistically independent, which is
// what turns (seed, stream, index) into unrelated seeds.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Named streams. A stream constant's high 32 bits tell it apart from every other stream and the
// index (0 <= index < 2^32) occupies the low bits, so (stream, index) pairs never coincide.
namespace streams {
inline constexpr std::uint64_t kFrame = 0;  // per trajectory frame: lasers, then degradations.
inline constexpr std::uint64_t kSettling = 0x5e771e5e771e0001ull;    // clutter physics.
inline constexpr std::uint64_t kOdometry = 0x0d0e7e50d0e70002ull;    // odometry noise, per lap.
inline constexpr std::uint64_t kDetector = 0xde7ec7ed00000000ull;    // per detector of a run.
inline constexpr std::uint64_t kLocalizer = 0x10ca112e00000000ull;   // per localizer of a run.
inline constexpr std::uint64_t kDepthViews = 0xde97450000000000ull;  // sr-eval: per view.
inline constexpr std::uint64_t kTransform = 0x7a5f0e4d00000000ull;   // stress: per transform.
}  // namespace streams

// The seed of stream `stream`, element `index`, of a run seeded with `seed`:
// SplitMix64(seed ^ SplitMix64(stream ^ index)). With stream kFrame this is the per-frame seed
// of semloc-dataset/1 writers, so a dataset is reproduced exactly by the same command.
constexpr std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream,
                                   std::uint64_t index = 0) {
  return SplitMix64(seed ^ SplitMix64(stream ^ index));
}

}  // namespace semloc
