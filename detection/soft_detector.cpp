#include "detection/soft_detector.h"

#include <algorithm>
#include <mutex>
#include <opencv2/core.hpp>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "detection/internal/filters.h"
#include "detection/internal/geometry.h"
#include "detection/internal/soft_level_pass.h"
#include "detection/internal/soft_templates.h"

namespace semloc::detection {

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

struct SoftDetector::Workspace::Buffers : internal::DetectBuffers {
  std::vector<internal::DetectBuffers> others;  // for the second and further threads.
};

SoftDetector::Workspace::Workspace() : buffers_(std::make_unique<Buffers>()) {}
SoftDetector::Workspace::~Workspace() = default;
SoftDetector::Workspace::Workspace(Workspace&&) noexcept = default;
SoftDetector::Workspace& SoftDetector::Workspace::operator=(Workspace&&) noexcept = default;

struct SoftDetector::Impl {
  SoftDetectorOptions options;
  PanoramaCamera camera;
  internal::LevelSize base;
  std::vector<internal::PreparedTemplate> templates;
  std::vector<internal::Level> levels;
  std::vector<std::vector<char>> row_in_band;  // per template, per base row.
  internal::ColourQuantiser quantiser{4};
  // Detect(rgb)'s workspace; a call that finds it taken uses a temporary one.
  std::mutex workspace_mutex;
  Workspace workspace;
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
  std::vector<Problem> problems = internal::TemplateProblems(templates, block, camera);
  if (!problems.empty()) throw InputError(std::move(problems));

  for (const SoftTemplate& t : templates) {
    impl_->templates.push_back(internal::PrepareTemplate(t, options));
  }
  impl_->quantiser = internal::ColourQuantiser(options.hqc_levels_per_channel);
  for (double scale : options.scales) {
    impl_->levels.push_back(
        internal::PlanLevel(scale, camera, impl_->base, impl_->templates, options));
  }
  for (const SoftTemplate& t : templates) {
    const ElevationBand band =
        t.band.value_or(ElevationBand{options.band_min_elevation, options.band_max_elevation});
    impl_->row_in_band.push_back(internal::RowsInBand(band, camera, impl_->base, block));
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
  std::unique_lock lock(impl_->workspace_mutex, std::try_to_lock);
  if (lock.owns_lock()) return Detect(rgb, impl_->workspace);
  Workspace temporary;
  return Detect(rgb, temporary);
}

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb, Workspace& workspace) const {
  return Detect(rgb, workspace, 1);
}

namespace {

void CheckPanoramaRgb(const ImageRgb8& rgb, const PanoramaCamera& camera) {
  if (rgb.empty() || rgb.width < 1 || rgb.height < 1) {
    throw InputError(
        Problem{.key = "panorama rgb", .value = "empty image", .expected = "expected pixels"});
  }
  if (rgb.channels != 3) {
    throw InputError(Problem{.key = "panorama rgb",
                             .value = std::to_string(rgb.channels) + " channel(s)",
                             .expected = "expected an 8-bit image with 3 channels (R, G, B)"});
  }
  if (rgb.width != camera.width || rgb.height != camera.height) {
    throw InputError(
        Problem{.key = "panorama rgb",
                .value = std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + " px",
                .expected = "expected the detector's " + std::to_string(camera.width) + "x" +
                            std::to_string(camera.height) + " px"});
  }
}

// Levels in groups of about equal pixel counts (largest first, each to the lightest group):
// one group per thread, each with its own buffers and maxima, merged by max (exact, so the
// result has the same bits for any number of threads). Only levels some template fits; at
// least one group, none empty unless it is the only one.
std::vector<std::vector<int>> GroupLevels(const std::vector<internal::Level>& levels,
                                          int max_threads) {
  std::vector<std::vector<int>> groups(std::max(1, max_threads));
  std::vector<int> order;
  for (int l = 0; l < static_cast<int>(levels.size()); ++l) {
    if (levels[l].any_fits) order.push_back(l);
  }
  const auto pixels = [&](int l) {
    return static_cast<double>(levels[l].size.width_px) * levels[l].size.height_px;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return pixels(a) > pixels(b); });
  std::vector<double> load(groups.size(), 0.0);
  for (int l : order) {
    const size_t g = std::min_element(load.begin(), load.end()) - load.begin();
    groups[g].push_back(l);
    load[g] += pixels(l);
  }
  while (groups.size() > 1 && groups.back().empty()) groups.pop_back();
  return groups;
}

// Eq. 4 (and V-A's max over the variants), the per-feature maxima and the 1D heatmap of
// template t from the maxima over levels.
ClassHeatmaps HeatmapsOf(const internal::PreparedTemplate& prepared, int t,
                         const std::vector<float>& maxima, int num_variants,
                         const internal::LevelSize& base, const std::vector<char>& row_in_band,
                         const PanoramaCamera& camera, int num_bins) {
  const int bw = base.width_blocks, bh = base.height_blocks;
  const size_t base_size = static_cast<size_t>(bw) * bh;
  ClassHeatmaps maps;
  maps.class_name = prepared.class_name;
  maps.class_id = prepared.class_id;
  maps.heatmap = ImageF32(bw, bh, 1);
  maps.hoge = ImageF32(bw, bh, 1);
  maps.hqc = ImageF32(bw, bh, 1);
  for (int v = 0; v < num_variants; ++v) {
    const float* hoge_max = &maxima[((t * num_variants + v) * 2 + 0) * base_size];
    const float* hqc_max = &maxima[((t * num_variants + v) * 2 + 1) * base_size];
    for (size_t i = 0; i < base_size; ++i) {
      const float a = hoge_max[i], b = hqc_max[i];
      maps.heatmap.data[i] = std::max(maps.heatmap.data[i], a * b);  // eq. 4, then V-A's max.
      maps.hoge.data[i] = std::max(maps.hoge.data[i], a);
      maps.hqc.data[i] = std::max(maps.hqc.data[i], b);
    }
  }
  std::vector<float> columns(bw, 0.0f);
  for (int y = 0; y < bh; ++y) {
    if (!row_in_band[y]) continue;
    const float* row = &maps.heatmap.data[static_cast<size_t>(y) * bw];
    for (int x = 0; x < bw; ++x) columns[x] = std::max(columns[x], row[x]);
  }
  maps.bearing = ColumnsToBearingHeatmap(columns, camera, maps.class_id, num_bins);
  return maps;
}

}  // namespace

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb, Workspace& workspace,
                                   int max_threads) const {
  const Impl& im = *impl_;
  CheckPanoramaRgb(rgb, im.camera);
  if (!workspace.buffers_) workspace.buffers_ = std::make_unique<Workspace::Buffers>();
  Workspace::Buffers& ws = *workspace.buffers_;
  const int num_templates = static_cast<int>(im.templates.size());
  const int num_variants = im.options.match_mirrored ? 2 : 1;
  const int bw = im.base.width_blocks, bh = im.base.height_blocks;
  const size_t base_size = static_cast<size_t>(bw) * bh;

  const std::vector<std::vector<int>> groups = GroupLevels(im.levels, max_threads);
  if (ws.others.size() + 1 < groups.size()) ws.others.resize(groups.size() - 1);
  const auto run_group = [&](int g) {
    internal::DetectBuffers& buffers = g == 0 ? ws : ws.others[g - 1];
    buffers.maxima.assign(base_size * num_templates * num_variants * 2, 0.0f);
    internal::HogeRowFilter hoge(im.options.hoge());
    for (int l : groups[g]) {
      const internal::LevelRun run{.level = im.levels[l],
                                   .templates = im.templates,
                                   .quantiser = im.quantiser,
                                   .num_variants = num_variants,
                                   .block = im.options.block_px,
                                   .base_width = bw,
                                   .base_size = base_size};
      internal::DetectLevel(run, rgb, hoge, buffers);
    }
  };
  const int num_groups = static_cast<int>(groups.size());
  if (num_groups == 1) {
    run_group(0);
  } else {
    cv::parallel_for_(
        cv::Range(0, num_groups),
        [&](const cv::Range& range) {
          for (int g = range.start; g < range.end; ++g) run_group(g);
        },
        num_groups);
    for (int g = 1; g < num_groups; ++g) {
      const std::vector<float>& other = ws.others[g - 1].maxima;
      for (size_t i = 0; i < ws.maxima.size(); ++i) ws.maxima[i] = std::max(ws.maxima[i], other[i]);
    }
  }

  SoftDetection detection;
  detection.block_px = im.options.block_px;
  for (int t = 0; t < num_templates; ++t) {
    detection.classes.push_back(HeatmapsOf(im.templates[t], t, ws.maxima, num_variants, im.base,
                                           im.row_in_band[t], im.camera, im.options.num_bins));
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
