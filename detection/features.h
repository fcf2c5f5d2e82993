#pragma once

#include <string>
#include <vector>

#include "core/image.h"

namespace semloc::detection {

// Options of the histogram of normalised gradient energies (HOGE, seed 000 Sec. III-A).
struct HogeOptions {
  int block_px = 4;          // side of a square block Omega_i (pixels); seed 000 is silent.
  double sigma_px = 1.0;     // Gaussian of the G2 filters (pixels); seed 000 is silent.
  int num_orientations = 8;  // seed 000 Fig. 2b: 8 orientations over [0, pi).
  // Noise floor of eq. 2 as a fraction of the expected maximum block energy (seed 000: 1 %).
  // The expected maximum is taken from the image itself (seed 000 does not say how): the
  // energy of a block every pixel of which gives the largest response that a step edge spanning
  // the image's grey range (max - min) can give. So eq. 2 stays invariant to I -> a I + b.
  double epsilon_fraction = 0.01;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// Options of the histograms of quantised colours (HQC, seed 000 Sec. III-B).
struct HqcOptions {
  int block_px = 4;            // n of the n x n blocks; seed 000 is silent.
  int levels_per_channel = 4;  // seed 000: k = 4, so k^3 = 64 colours.

  std::string Validate() const;
};

// One histogram per block of a regular grid of non-overlapping square blocks. Blocks that do not
// fit wholly in the image (the right and bottom remainder) are left out.
// Invariant: values.size() == width_blocks * height_blocks * num_bins; every histogram sums to 1.
struct BlockHistograms {
  int width_blocks = 0;
  int height_blocks = 0;
  int num_bins = 0;
  std::vector<float> values;  // index (by * width_blocks + bx) * num_bins + bin.

  float at(int bx, int by, int bin) const {
    return values[(static_cast<size_t>(by) * width_blocks + bx) * num_bins + bin];
  }
};

// Grey value 0.299 R + 0.587 G + 0.114 B of a 3-channel image (any range). Throws InputError if
// `rgb` does not have 3 channels.
ImageF32 GreyOf(const ImageF32& rgb);

// HOGE block histograms of a grey image (eq. 1-2): num_orientations normalised oriented
// energies of steerable second-derivative-of-Gaussian filters (Freeman & Adelson's G2 basis),
// then the normalised epsilon as the last bin ("no structure"), num_bins = num_orientations + 1.
// Orientation i is i * pi / num_orientations, measured from the image x axis (columns) towards
// +y (rows, down). `wrap_columns`: the image is a 360-degree panorama whose left and right edges
// meet, so filters wrap across the seam; otherwise borders are mirrored (also always at the top
// and bottom). Throws InputError if `grey` has more than one channel, a non-finite pixel, or is
// smaller than one block.
BlockHistograms ComputeHoge(const ImageF32& grey, const HogeOptions& options, bool wrap_columns);

// HQC block histograms of an RGB image with values in [0, 255]: each pixel goes to the nearest of
// the levels_per_channel^3 colours that sample the RGB cube uniformly (corners included), index
// (r * k + g) * k + b; each block's histogram is divided by its pixel count. Throws InputError if
// `rgb` is not 3-channel, has a non-finite pixel, or is smaller than one block.
BlockHistograms ComputeHqc(const ImageF32& rgb, const HqcOptions& options);

// An 8-bit RGB image as float in [0, 255]. Throws InputError naming `what` if it is not
// 3-channel or is empty.
ImageF32 ToFloatRgb(const ImageRgb8& rgb, const std::string& what);

}  // namespace semloc::detection
