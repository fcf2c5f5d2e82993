#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/image.h"

namespace semloc::multimodal {

// The image a patch is matched on (seed 002 sec. 4.1): intensity, or the Sobel gradient
// magnitude sqrt(G_h^2 + G_v^2) of it (footnote 6).
enum class PatchChannel { kIntensity, kGradient };

// One entry of the patch dictionary: the patch g_f, cut from a training window, the channel T_f
// it was cut from, and where it sat in that window. Its spatial mask w_f is a
// mask_size x mask_size square of positions centred on that place.
struct PatchFeature {
  PatchChannel channel = PatchChannel::kIntensity;
  ImageF32 patch;    // 1 channel, 4..16 px a side in the paper.
  int offset_x = 0;  // patch's top-left corner in the window, pixels.
  int offset_y = 0;
};

struct PatchDictionary {
  int window_width = 32;  // the normalized window the patches were cut from, pixels.
  int window_height = 32;
  int mask_size = 7;  // w_f: 7 x 7 in the paper; odd, >= 1.
  std::vector<PatchFeature> patches;

  // Every violated invariant, one per line ("PatchDictionary.patches[3]: ..."), or "".
  std::string Validate() const;
};

// An image's two channels as float32 (intensity in [0, 255], the gradient magnitude of it).
struct PatchChannels {
  ImageF32 intensity;
  ImageF32 gradient;
};

// Channels of an RGB image (intensity = the luma of OpenCV's RGB-to-grey conversion).
PatchChannels MakePatchChannels(const ImageRgb8& rgb);

// Every window's intensity statistics of one image's channels, for the normalization of the
// cross-correlation: computed once per image (integral images) and per patch size on first
// use, then shared by every patch of that size of every dictionary matched on the image. Not
// thread-safe; the channels must outlive it.
class WindowStatistics {
 public:
  explicit WindowStatistics(const PatchChannels& channels);
  ~WindowStatistics();
  WindowStatistics(const WindowStatistics&) = delete;
  WindowStatistics& operator=(const WindowStatistics&) = delete;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The normalized cross-correlation of `patch` at every placement in `image` (zero-mean,
// unit-norm, as OpenCV's TM_CCOEFF_NORMED): result(x, y) for the patch's top-left at (x, y), of
// size (W - w + 1) x (H - h + 1), in [-1, 1]. Placements where the image is flat (variance below
// 1e-6 per pixel) give 0, as does a flat patch. Throws InputError if the patch is empty or
// larger than the image.
ImageF32 NormalizedCrossCorrelation(const ImageF32& image, const ImageF32& patch);

// Seed 002's feature responses v^f(x, y) = max over w_f |T_f(I) (x) g_f| for every window
// top-left (x, y) of the image at this scale: one map per dictionary entry, each of size
// (W - window_width + 1) x (H - window_height + 1). Mask positions outside the correlation map
// are skipped. `statistics` (of these channels) may be shared between calls on the same image;
// null: computed here. Throws InputError if the dictionary is invalid or the image smaller than
// a window.
std::vector<ImageF32> PatchResponses(const PatchChannels& channels,
                                     const PatchDictionary& dictionary,
                                     WindowStatistics* statistics = nullptr);

}  // namespace semloc::multimodal
