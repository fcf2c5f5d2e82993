#include "detection/soft_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "detection/internal/filters.h"
#include "detection/internal/geometry.h"

namespace semloc::detection {
namespace {

// Square roots of block histograms as one float plane per bin, rows zero-padded to
// `padded_rows` so that the circular correlation of the DFT is linear vertically; columns are
// not padded, so it wraps horizontally exactly as the panorama does.
std::vector<cv::Mat> SqrtPlanes(const BlockHistograms& h, int padded_rows, int padded_cols) {
  std::vector<cv::Mat> planes(h.num_bins);
  for (int bin = 0; bin < h.num_bins; ++bin) {
    planes[bin] = cv::Mat::zeros(padded_rows, padded_cols, CV_32F);
  }
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) {
      const float* values = &h.values[(static_cast<size_t>(by) * h.width_blocks + bx) * h.num_bins];
      for (int bin = 0; bin < h.num_bins; ++bin) {
        if (values[bin] > 0.0f) planes[bin].at<float>(by, bx) = std::sqrt(values[bin]);
      }
    }
  }
  return planes;
}

// The spectrum of each plane with a non-zero value; empty Mat for all-zero planes, which add
// nothing to a correlation, and for planes `wanted` leaves out (no template has that bin).
std::vector<cv::Mat> Spectra(const std::vector<cv::Mat>& planes, int nonzero_rows,
                             const std::vector<char>* wanted = nullptr) {
  std::vector<cv::Mat> spectra(planes.size());
  for (size_t i = 0; i < planes.size(); ++i) {
    if (wanted && !(*wanted)[i]) continue;
    if (cv::countNonZero(planes[i]) == 0) continue;
    cv::dft(planes[i], spectra[i], 0, nonzero_rows);
  }
  return spectra;
}

struct FeatureSpectra {
  std::vector<cv::Mat> hoge;
  std::vector<cv::Mat> hqc;
};

// One template variant (original or mirrored) at one pyramid level.
struct VariantLevel {
  FeatureSpectra spectra;
  std::vector<int> columns;  // internal::PlacementColumns.
  std::vector<int> rows;     // internal::PlacementRows; -1 = no placement.
};

struct Level {
  double scale = 1.0;
  internal::LevelSize size;
  int padded_rows = 0;
  std::vector<std::vector<VariantLevel>> variants;  // [template][variant].
  std::vector<char> hqc_used;  // per HQC bin: some template variant has it at this level.
};

struct PreparedTemplate {
  std::string class_name;
  int class_id = 0;
  int width_blocks = 0;
  int height_blocks = 0;
  int used_blocks = 0;                // b_T of eq. 3: blocks that take part (see SoftTemplate).
  std::vector<BlockHistograms> hoge;  // per variant.
  std::vector<BlockHistograms> hqc;
};

ImageRgb8 CropToBlocks(const ImageRgb8& image, int block) {
  const int w = image.width / block * block;
  const int h = image.height / block * block;
  const int u0 = (image.width - w) / 2;
  const int v0 = (image.height - h) / 2;
  ImageRgb8 out(w, h, image.channels);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < image.channels; ++c) out.at(u, v, c) = image.at(u0 + u, v0 + v, c);
    }
  }
  return out;
}

// Per block of a block-cropped mask: 1 if at least `min_coverage` of its pixels are non-zero.
std::vector<char> UsedBlocks(const ImageRgb8& mask, int block, double min_coverage) {
  const int wb = mask.width / block, hb = mask.height / block;
  std::vector<char> used(static_cast<size_t>(wb) * hb, 0);
  for (int by = 0; by < hb; ++by) {
    for (int bx = 0; bx < wb; ++bx) {
      int covered = 0;
      for (int v = by * block; v < (by + 1) * block; ++v)
        for (int u = bx * block; u < (bx + 1) * block; ++u) covered += mask.at(u, v) != 0;
      used[static_cast<size_t>(by) * wb + bx] = covered >= min_coverage * block * block;
    }
  }
  return used;
}

// Zeroes the histograms of blocks that do not take part, so they add nothing to eq. 3's Corr.
void KeepUsedBlocks(const std::vector<char>& used, BlockHistograms& h) {
  for (size_t i = 0; i < used.size(); ++i) {
    if (used[i]) continue;
    std::fill_n(h.values.begin() + i * h.num_bins, h.num_bins, 0.0f);
  }
}

// acc += a * conj(b) for CCS-packed spectra of one size (cv::dft of a real matrix): in every row
// the columns 1 .. (even width ? width - 2 : width - 1) hold (re, im) pairs; column 0, and the last
// column of an even width, hold real values in row 0 (and the last row of an even height) and
// vertical (re, im) pairs in the rows between. One pass, no temporaries: this multiply-accumulate
// over channels is where the detector spends most of its time.
void MultiplyConjAccumulate(const cv::Mat& a, const cv::Mat& b, cv::Mat& acc) {
  const int rows = a.rows, cols = a.cols;
  const int last_pair_col = cols % 2 == 0 ? cols - 2 : cols - 1;
  for (int y = 0; y < rows; ++y) {
    const float* pa = a.ptr<float>(y);
    const float* pb = b.ptr<float>(y);
    float* out = acc.ptr<float>(y);
    for (int x = 1; x < last_pair_col; x += 2) {
      const float ar = pa[x], ai = pa[x + 1], br = pb[x], bi = pb[x + 1];
      out[x] += ar * br + ai * bi;
      out[x + 1] += ai * br - ar * bi;
    }
  }
  const int special_cols = cols % 2 == 0 ? 2 : 1;
  for (int k = 0; k < special_cols; ++k) {
    const int x = k == 0 ? 0 : cols - 1;
    acc.at<float>(0, x) += a.at<float>(0, x) * b.at<float>(0, x);
    const int last_pair_row = rows % 2 == 0 ? rows - 2 : rows - 1;
    for (int y = 1; y < last_pair_row; y += 2) {
      const float ar = a.at<float>(y, x), ai = a.at<float>(y + 1, x);
      const float br = b.at<float>(y, x), bi = b.at<float>(y + 1, x);
      acc.at<float>(y, x) += ar * br + ai * bi;
      acc.at<float>(y + 1, x) += ai * br - ar * bi;
    }
    if (rows % 2 == 0) {
      acc.at<float>(rows - 1, x) += a.at<float>(rows - 1, x) * b.at<float>(rows - 1, x);
    }
  }
}

// HQC of eq. 3's image side as pixel counts per colour plane ([colour][block row][block column]),
// the same quantisation as ComputeHqc but laid out so that one colour's plane is read in order.
std::vector<std::uint8_t> HqcCounts(const ImageF32& rgb, int block, int k, int width_blocks,
                                    int height_blocks) {
  std::vector<std::uint8_t> counts(static_cast<size_t>(k) * k * k * width_blocks * height_blocks,
                                   0);
  const size_t plane = static_cast<size_t>(width_blocks) * height_blocks;
  for (int v = 0; v < height_blocks * block; ++v) {
    const float* row = &rgb.data[static_cast<size_t>(v) * rgb.width * 3];
    const size_t row_offset = static_cast<size_t>(v / block) * width_blocks;
    for (int u = 0; u < width_blocks * block; ++u) {
      const int index = internal::ColourIndex(row[3 * u], row[3 * u + 1], row[3 * u + 2], k);
      ++counts[index * plane + row_offset + u / block];
    }
  }
  return counts;
}

// max over levels (eq. 3) of one feature's level correlations, on the base grid.
void MaxIntoBase(const cv::Mat& correlation, double inverse_blocks, const VariantLevel& variant,
                 ImageF32& base) {
  if (correlation.empty()) return;
  for (int y = 0; y < base.height; ++y) {
    const int by = variant.rows[y];
    if (by < 0) continue;
    const float* row = correlation.ptr<float>(by);
    float* out = &base.data[static_cast<size_t>(y) * base.width];
    for (int x = 0; x < base.width; ++x) {
      const float value =
          std::clamp(static_cast<float>(row[variant.columns[x]] * inverse_blocks), 0.0f, 1.0f);
      out[x] = std::max(out[x], value);
    }
  }
}

}  // namespace

HogeOptions SoftDetectorOptions::hoge() const {
  HogeOptions o;
  o.block_px = block_px;
  o.sigma_px = sigma_px;
  o.epsilon_fraction = epsilon_fraction;
  return o;
}

HqcOptions SoftDetectorOptions::hqc() const {
  HqcOptions o;
  o.block_px = block_px;
  o.levels_per_channel = hqc_levels_per_channel;
  return o;
}

std::string SoftDetectorOptions::Validate() const {
  std::ostringstream out;
  out << hoge().Validate() << hqc().Validate();
  // HQC pixel counts per block are kept in 8 bits.
  if (block_px > 15) out << "SoftDetectorOptions.block_px = " << block_px << ": must be <= 15\n";
  if (scales.empty()) out << "SoftDetectorOptions.scales is empty: give at least one scale\n";
  for (size_t i = 0; i < scales.size(); ++i) {
    if (!(scales[i] > 0.0 && scales[i] <= 4.0)) {
      out << "SoftDetectorOptions.scales[" << i << "] = " << scales[i] << ": must be in (0, 4]\n";
    }
  }
  if (num_bins < 1) out << "SoftDetectorOptions.num_bins = " << num_bins << ": must be >= 1\n";
  if (!(min_mask_coverage > 0.0 && min_mask_coverage <= 1.0)) {
    out << "SoftDetectorOptions.min_mask_coverage = " << min_mask_coverage
        << ": must be in (0, 1]\n";
  }
  if (!(band_min_elevation < band_max_elevation)) {
    out << "SoftDetectorOptions.band_min_elevation = " << band_min_elevation
        << ": must be < band_max_elevation = " << band_max_elevation << "\n";
  }
  return out.str();
}

struct SoftDetector::Impl {
  SoftDetectorOptions options;
  PanoramaCamera camera;
  internal::LevelSize base;
  std::vector<PreparedTemplate> templates;
  std::vector<Level> levels;
  std::vector<char> row_in_band;  // per base row.
};

SoftDetector::SoftDetector(const SoftDetectorOptions& options, std::vector<SoftTemplate> templates,
                           const PanoramaCamera& camera)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(camera.Validate(), "camera");
  impl_->options = options;
  impl_->camera = camera;
  const int block = options.block_px;
  impl_->base = internal::PyramidLevelSize(camera.width, camera.height, 1.0, block);
  if (impl_->base.height_blocks < 1) {
    throw InputError(
        Problem{.key = "camera.height",
                .value = std::to_string(camera.height),
                .expected = "expected at least one block of " + std::to_string(block) + " px"});
  }

  std::vector<Problem> problems;
  for (const SoftTemplate& t : templates) {
    const std::string key = "template '" + t.class_name + "'";
    const ImageRgb8& im = t.image;
    if (im.empty() || im.width < 1 || im.height < 1) {
      problems.push_back({.key = key, .value = "empty image", .expected = "expected pixels"});
    } else if (im.channels != 3) {
      problems.push_back({.key = key,
                          .value = std::to_string(im.channels) + " channel(s)",
                          .expected = "expected an 8-bit image with 3 channels (R, G, B)"});
    } else if (im.width < block || im.height < block) {
      problems.push_back(
          {.key = key,
           .value = std::to_string(im.width) + "x" + std::to_string(im.height) + " px",
           .expected = "expected at least one block, " + std::to_string(block) + "x" +
                       std::to_string(block) + " px"});
    } else if (!t.mask.empty() &&
               (t.mask.width != im.width || t.mask.height != im.height || t.mask.channels != 1)) {
      problems.push_back(
          {.key = key + " mask",
           .value = std::to_string(t.mask.width) + "x" + std::to_string(t.mask.height) + "x" +
                    std::to_string(t.mask.channels),
           .expected = "expected one channel of the image's " + std::to_string(im.width) + "x" +
                       std::to_string(im.height) + " px"});
    } else if (im.width > camera.width || im.height > camera.height) {
      problems.push_back(
          {.key = key,
           .value = std::to_string(im.width) + "x" + std::to_string(im.height) + " px",
           .expected = "expected at most the panorama's " + std::to_string(camera.width) + "x" +
                       std::to_string(camera.height) + " px"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  for (const SoftTemplate& t : templates) {
    PreparedTemplate prepared;
    prepared.class_name = t.class_name;
    prepared.class_id = t.class_id;
    const ImageRgb8 cropped = CropToBlocks(t.image, block);
    const ImageRgb8 cropped_mask = t.mask.empty() ? ImageRgb8(cropped.width, cropped.height, 1, 1)
                                                  : CropToBlocks(t.mask, block);
    std::vector<ImageRgb8> variants = {cropped}, masks = {cropped_mask};
    if (options.match_mirrored) {
      variants.push_back(MirrorImage(cropped));
      masks.push_back(MirrorImage(cropped_mask));
    }
    for (size_t v = 0; v < variants.size(); ++v) {
      const ImageF32 rgb = ToFloatRgb(variants[v], "template '" + t.class_name + "'");
      // A template is a crop, not a panorama: its borders are mirrored, never wrapped.
      prepared.hoge.push_back(ComputeHoge(GreyOf(rgb), options.hoge(), false));
      prepared.hqc.push_back(ComputeHqc(rgb, options.hqc()));
      const std::vector<char> used = UsedBlocks(masks[v], block, options.min_mask_coverage);
      KeepUsedBlocks(used, prepared.hoge.back());
      KeepUsedBlocks(used, prepared.hqc.back());
      prepared.used_blocks = static_cast<int>(std::count(used.begin(), used.end(), 1));
    }
    if (prepared.used_blocks == 0) {
      throw InputError(Problem{.key = "template '" + t.class_name + "' mask",
                               .expected = "expected at least one block " +
                                           std::to_string(options.min_mask_coverage) +
                                           " covered by the object"});
    }
    prepared.width_blocks = prepared.hoge[0].width_blocks;
    prepared.height_blocks = prepared.hoge[0].height_blocks;
    impl_->templates.push_back(std::move(prepared));
  }

  for (double scale : options.scales) {
    Level level;
    level.scale = scale;
    level.size = internal::PyramidLevelSize(camera.width, camera.height, scale, block);
    int tallest = 1;
    for (const auto& t : impl_->templates) tallest = std::max(tallest, t.height_blocks);
    level.padded_rows = cv::getOptimalDFTSize(level.size.height_blocks + tallest - 1);
    const int k = options.hqc_levels_per_channel;
    level.hqc_used.assign(static_cast<size_t>(k) * k * k, 0);
    const double height_ratio = static_cast<double>(level.size.height_px) / impl_->base.height_px;
    for (const auto& t : impl_->templates) {
      std::vector<VariantLevel> per_variant;
      for (size_t v = 0; v < t.hoge.size(); ++v) {
        VariantLevel vl;
        vl.rows = internal::PlacementRows(impl_->base.height_blocks, height_ratio,
                                          level.size.height_blocks, t.height_blocks);
        if (t.width_blocks <= level.size.width_blocks &&
            std::any_of(vl.rows.begin(), vl.rows.end(), [](int r) { return r >= 0; })) {
          vl.columns = internal::PlacementColumns(impl_->base.width_blocks, level.size.width_blocks,
                                                  t.width_blocks);
          vl.spectra.hoge = Spectra(
              SqrtPlanes(t.hoge[v], level.padded_rows, level.size.width_blocks), t.height_blocks);
          vl.spectra.hqc = Spectra(SqrtPlanes(t.hqc[v], level.padded_rows, level.size.width_blocks),
                                   t.height_blocks);
        } else {
          // The template does not fit this level: it adds nothing to the maximum over scales.
          std::fill(vl.rows.begin(), vl.rows.end(), -1);
        }
        for (size_t bin = 0; bin < vl.spectra.hqc.size(); ++bin) {
          if (!vl.spectra.hqc[bin].empty()) level.hqc_used[bin] = 1;
        }
        per_variant.push_back(std::move(vl));
      }
      level.variants.push_back(std::move(per_variant));
    }
    impl_->levels.push_back(std::move(level));
  }

  impl_->row_in_band.resize(impl_->base.height_blocks);
  const double row_px = static_cast<double>(camera.height) / impl_->base.height_px * block;
  for (int y = 0; y < impl_->base.height_blocks; ++y) {
    const double elevation = camera.ElevationOfY((y + 0.5) * row_px);
    impl_->row_in_band[y] =
        elevation >= options.band_min_elevation && elevation <= options.band_max_elevation;
  }
}

SoftDetector::~SoftDetector() = default;
SoftDetector::SoftDetector(SoftDetector&&) noexcept = default;
SoftDetector& SoftDetector::operator=(SoftDetector&&) noexcept = default;

const SoftDetectorOptions& SoftDetector::options() const { return impl_->options; }
const PanoramaCamera& SoftDetector::camera() const { return impl_->camera; }

SoftDetection SoftDetector::Detect(const Panorama& panorama) const {
  if (panorama.camera.width != impl_->camera.width ||
      panorama.camera.height != impl_->camera.height) {
    throw InputError(Problem{
        .key = "panorama.camera",
        .value =
            std::to_string(panorama.camera.width) + "x" + std::to_string(panorama.camera.height),
        .expected = "expected the detector's " + std::to_string(impl_->camera.width) + "x" +
                    std::to_string(impl_->camera.height)});
  }
  return Detect(panorama.rgb);
}

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb) const {
  const Impl& im = *impl_;
  const ImageF32 full = ToFloatRgb(rgb, "panorama rgb");
  if (rgb.width != im.camera.width || rgb.height != im.camera.height) {
    throw InputError(
        Problem{.key = "panorama rgb",
                .value = std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + " px",
                .expected = "expected the detector's " + std::to_string(im.camera.width) + "x" +
                            std::to_string(im.camera.height) + " px"});
  }
  const int num_templates = static_cast<int>(im.templates.size());
  const int num_variants = im.options.match_mirrored ? 2 : 1;
  const int bw = im.base.width_blocks, bh = im.base.height_blocks;
  // [template][variant] eq. 3 maxima over levels, per feature.
  std::vector<std::vector<ImageF32>> hoge(num_templates), hqc(num_templates);
  for (int t = 0; t < num_templates; ++t) {
    hoge[t].assign(num_variants, ImageF32(bw, bh, 1));
    hqc[t].assign(num_variants, ImageF32(bw, bh, 1));
  }

  const int k = im.options.hqc_levels_per_channel;
  const int block = im.options.block_px;
  // HQC counts of a block are at most block^2 pixels (Validate keeps that below 256).
  std::vector<float> sqrt_of_count(block * block + 1);
  for (int n = 0; n <= block * block; ++n) {
    sqrt_of_count[n] = std::sqrt(static_cast<float>(n) / (block * block));
  }
  for (const Level& level : im.levels) {
    // Level 1 is the panorama itself: no 12 MB copy of it (fresh pages cost more than the copy).
    const bool same_size = level.size.width_px == full.width && level.size.height_px == full.height;
    const ImageF32 resized =
        same_size ? ImageF32{}
                  : internal::ResizeArea(full, level.size.width_px, level.size.height_px);
    const ImageF32& image = same_size ? full : resized;
    const BlockHistograms hoge_blocks = ComputeHoge(GreyOf(image), im.options.hoge(), true);
    const int rows = level.size.height_blocks, cols = level.size.width_blocks;
    const std::vector<std::uint8_t> hqc_counts = HqcCounts(image, block, k, cols, rows);
    // One accumulator per template, variant and feature (0 HOGE, 1 HQC); each image channel is
    // transformed once into `spectrum` and multiplied into every accumulator that needs it, so
    // the image's spectra are never all held at once.
    const int num_acc = num_templates * num_variants * 2;
    std::vector<cv::Mat> acc(num_acc);
    std::vector<char> touched(num_acc, 0);
    cv::Mat plane = cv::Mat::zeros(level.padded_rows, cols, CV_32F), spectrum;
    auto feed = [&](int feature, int bin) {
      cv::dft(plane, spectrum, 0, rows);
      for (int t = 0; t < num_templates; ++t) {
        for (int v = 0; v < num_variants; ++v) {
          const VariantLevel& variant = level.variants[t][v];
          if (variant.columns.empty()) continue;
          const std::vector<cv::Mat>& templ =
              feature == 0 ? variant.spectra.hoge : variant.spectra.hqc;
          if (templ[bin].empty()) continue;
          const int a = (t * num_variants + v) * 2 + feature;
          if (!touched[a]) acc[a] = cv::Mat::zeros(spectrum.size(), CV_32F), touched[a] = 1;
          MultiplyConjAccumulate(spectrum, templ[bin], acc[a]);
        }
      }
    };
    for (int bin = 0; bin < hoge_blocks.num_bins; ++bin) {
      bool any = false;
      for (int by = 0; by < rows; ++by) {
        float* out = plane.ptr<float>(by);
        for (int bx = 0; bx < cols; ++bx) {
          const float value = hoge_blocks.at(bx, by, bin);
          out[bx] = value > 0.0f ? std::sqrt(value) : 0.0f;
          any = any || value > 0.0f;
        }
      }
      if (any) feed(0, bin);
    }
    const size_t plane_size = static_cast<size_t>(cols) * rows;
    for (int bin = 0; bin < k * k * k; ++bin) {
      if (!level.hqc_used[bin]) continue;
      const std::uint8_t* counts = &hqc_counts[bin * plane_size];
      if (std::all_of(counts, counts + plane_size, [](std::uint8_t c) { return c == 0; })) continue;
      for (int by = 0; by < rows; ++by) {
        float* out = plane.ptr<float>(by);
        for (int bx = 0; bx < cols; ++bx) out[bx] = sqrt_of_count[counts[by * cols + bx]];
      }
      feed(1, bin);
    }
    cv::Mat correlation;
    for (int t = 0; t < num_templates; ++t) {
      const double inverse_blocks = 1.0 / im.templates[t].used_blocks;  // b_T, eq. 3.
      for (int v = 0; v < num_variants; ++v) {
        for (int feature = 0; feature < 2; ++feature) {
          const int a = (t * num_variants + v) * 2 + feature;
          if (!touched[a]) continue;  // no channel in common: adds nothing to the maximum.
          cv::dft(acc[a], correlation, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
          MaxIntoBase(correlation, inverse_blocks, level.variants[t][v],
                      feature == 0 ? hoge[t][v] : hqc[t][v]);
        }
      }
    }
  }

  SoftDetection detection;
  detection.block_px = im.options.block_px;
  for (int t = 0; t < num_templates; ++t) {
    ClassHeatmaps maps;
    maps.class_name = im.templates[t].class_name;
    maps.class_id = im.templates[t].class_id;
    maps.heatmap = ImageF32(bw, bh, 1);
    maps.hoge = ImageF32(bw, bh, 1);
    maps.hqc = ImageF32(bw, bh, 1);
    for (int v = 0; v < num_variants; ++v) {
      for (size_t i = 0; i < maps.heatmap.data.size(); ++i) {
        const float a = hoge[t][v].data[i], b = hqc[t][v].data[i];
        maps.heatmap.data[i] = std::max(maps.heatmap.data[i], a * b);  // eq. 4, then V-A's max.
        maps.hoge.data[i] = std::max(maps.hoge.data[i], a);
        maps.hqc.data[i] = std::max(maps.hqc.data[i], b);
      }
    }
    std::vector<float> columns(bw, 0.0f);
    for (int y = 0; y < bh; ++y) {
      if (!im.row_in_band[y]) continue;
      const float* row = &maps.heatmap.data[static_cast<size_t>(y) * bw];
      for (int x = 0; x < bw; ++x) columns[x] = std::max(columns[x], row[x]);
    }
    maps.bearing = ColumnsToBearingHeatmap(columns, im.camera, maps.class_id, im.options.num_bins);
    detection.classes.push_back(std::move(maps));
  }
  return detection;
}

BearingHeatmap ColumnsToBearingHeatmap(const std::vector<float>& column_values,
                                       const PanoramaCamera& camera, int class_id, int num_bins) {
  BearingHeatmap heatmap(class_id, num_bins);
  const int n = static_cast<int>(column_values.size());
  const double column_px = static_cast<double>(camera.width) / n;
  if (num_bins <= n) {
    // Every bin is at least as wide as a column, so it holds at least one column centre.
    for (int x = 0; x < n; ++x) {
      const int bin = heatmap.BinOfBearing(camera.BearingOfX((x + 0.5) * column_px));
      heatmap.values[bin] = std::max(heatmap.values[bin], static_cast<double>(column_values[x]));
    }
  } else {
    for (int bin = 0; bin < num_bins; ++bin) {
      const double x = camera.XOfBearing(heatmap.BearingOfBin(bin)) / column_px - 0.5;
      const double x0 = std::floor(x);
      const double f = x - x0;
      const int i0 = ((static_cast<int>(x0) % n) + n) % n;
      const int i1 = (i0 + 1) % n;
      heatmap.values[bin] = (1.0 - f) * column_values[i0] + f * column_values[i1];
    }
  }
  return heatmap;
}

ImageRgb8 MirrorImage(const ImageRgb8& image) {
  ImageRgb8 out(image.width, image.height, image.channels);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      for (int c = 0; c < image.channels; ++c) {
        out.at(u, v, c) = image.at(image.width - 1 - u, v, c);
      }
    }
  }
  return out;
}

}  // namespace semloc::detection
