#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/image.h"
#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "detection/features.h"

namespace semloc::detection {

// Options for SoftDetector. Defaults follow seed 000 where it gives a value; where it does not,
// the comment says so.
struct SoftDetectorOptions {
  int block_px = 4;                // side of a HOGE and HQC block (seed 000 is silent).
  double sigma_px = 1.0;           // G2 filter Gaussian, pixels (seed 000 is silent).
  double epsilon_fraction = 0.01;  // seed 000 III-A: 1 % of the expected maximum response.
  int hqc_levels_per_channel = 4;  // seed 000 III-B: k = 4, 64 colours.
  // Pyramid levels I^s of eq. 3 (image scale factors, each in (0, 4]); seed 000 gives no values.
  // Levels below 1 find landmarks that look larger than their template.
  std::vector<double> scales = {1.0, 0.75, 0.5};
  bool match_mirrored = true;  // seed 000 V-A: max of the template's and its mirror's heatmap.
  // A masked template's block counts when at least this fraction of its pixels is object.
  double min_mask_coverage = 0.5;
  int num_bins = 360;  // BearingHeatmap bins (1 degree each).
  // Rows whose centre elevation lies in this band (radians) feed the 1D heatmaps of templates
  // without a band of their own (SoftTemplate::band; seed 000 takes the whole column).
  double band_min_elevation = -1.5707963267948966;
  double band_max_elevation = 1.5707963267948966;

  HogeOptions hoge() const;
  HqcOptions hqc() const;
  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// An elevation band (radians above the camera's horizontal plane), min <= max; the rows of a
// 2D heatmap whose centre elevation lies in it (bounds included) feed the 1D heatmap.
struct ElevationBand {
  double min_elevation = 0.0;
  double max_elevation = 0.0;
};

// One exemplar of a landmark class (seed 000 V-A: a single example per class), as an 8-bit RGB
// image; only its central whole number of blocks is used.
struct SoftTemplate {
  std::string class_name;
  int class_id = 0;  // 1-based, as in ObjectMap; copied into the heatmaps.
  ImageRgb8 image;
  // Optional object mask of `image`'s size, 1 channel, non-zero on the object. When given, only
  // blocks at least SoftDetectorOptions::min_mask_coverage covered by the object take part in
  // eq. 3 and b_T counts only those: background blocks of a crop would otherwise reward matches
  // with whatever stood behind the exemplar (seed 000 V-A notes this for its trashcan). Empty:
  // every block counts, as in seed 000.
  ImageRgb8 mask;
  // Optional elevation band of this class's 1D heatmap (ClassHeatmaps::bearing), replacing
  // SoftDetectorOptions' band for it. An extension beside seed 000, which takes the whole column:
  // a class known to appear only at some heights (a clock high on a wall, see
  // ElevationBandOfHeights in detection/templates.h) then takes its column maxima only there, so
  // clutter at other heights does not raise its heatmap. The 2D heatmap is not affected.
  std::optional<ElevationBand> band;
};

// Heatmaps of one class in one panorama.
struct ClassHeatmaps {
  std::string class_name;
  int class_id = 0;
  // H_T of eq. 4 (maximum over the template and its mirror) on the block grid of pyramid level
  // 1: pixel (X, Y) is the block whose centre is at panorama pixel ((X + 0.5), (Y + 0.5)) times
  // panorama_width / width and panorama_height_px_per_row; value at the template centre. [0, 1].
  ImageF32 heatmap;
  // Eq. 3 per feature (maximum over scales and, for display, over both template variants).
  ImageF32 hoge;
  ImageF32 hqc;
  // Column maxima of `heatmap` in the template's elevation band (SoftTemplate::band, else the
  // options' band), in bins.
  BearingHeatmap bearing;
};

struct SoftDetection {
  int block_px = 0;  // base-grid cell size in panorama pixels (horizontally exact).
  std::vector<ClassHeatmaps> classes;  // in template order.
};

// Turns a panorama into one BearingHeatmap per template class (seed 000 eq. 1-4): HOGE and HQC
// block histograms on an image pyramid, Bhattacharyya correlation with each template (and its
// mirror) wrapping across the panorama seam, computed directly on the block grid (templates are
// a few dozen blocks, so its cost grows with their area). Detect is const and its result depends
// on the input only: one detector can serve several threads.
class SoftDetector {
 public:
  // Prepares template features for panoramas of `camera`'s size. Throws
  // InputError for invalid options or camera, and for a template that is empty, not 8-bit
  // 3-channel, smaller than one block, or larger than the panorama, or whose band is not finite
  // with min <= max; the message names the class.
  SoftDetector(const SoftDetectorOptions& options, std::vector<SoftTemplate> templates,
               const PanoramaCamera& camera);
  ~SoftDetector();
  SoftDetector(SoftDetector&&) noexcept;
  SoftDetector& operator=(SoftDetector&&) noexcept;

  // Scratch memory of Detect (feature rows, level buffers), reused between calls so that a
  // panorama costs no fresh pages. Owned by the caller, one per thread; it sizes itself on first
  // use for the detector it is passed to.
  class Workspace {
   public:
    Workspace();
    ~Workspace();
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;

   private:
    friend class SoftDetector;
    struct Buffers;
    std::unique_ptr<Buffers> buffers_;
  };

  // Heatmaps of every class. Throws InputError if `rgb` is not 8-bit 3-channel of the camera's
  // size. Uses the detector's own workspace, or a temporary one while another thread holds it.
  SoftDetection Detect(const ImageRgb8& rgb) const;
  // The same with the caller's workspace; the result does not depend on its history.
  SoftDetection Detect(const ImageRgb8& rgb, Workspace& workspace) const;
  // The same on up to `max_threads` threads (pyramid levels side by side, on OpenCV's thread
  // pool, so cv::setNumThreads also bounds it); the same bits for any number of threads.
  SoftDetection Detect(const ImageRgb8& rgb, Workspace& workspace, int max_threads) const;
  // The same for a panorama (its rgb; its camera must have the detector's size).
  SoftDetection Detect(const Panorama& panorama) const;

  const SoftDetectorOptions& options() const;
  const PanoramaCamera& camera() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Bins of a BearingHeatmap from per-column values of a width-column grid over the panorama
// (column X centred at pixel (X + 0.5) * camera.width / width): each bin takes the maximum of the
// columns whose centre bearing falls into it, or, when there are more bins than columns, the
// linear interpolation (across the seam) at its centre.
BearingHeatmap ColumnsToBearingHeatmap(const std::vector<float>& column_values,
                                       const PanoramaCamera& camera, int class_id, int num_bins);

// The template image with its mirror image (left-right), for seed 000 V-A's flipped templates.
ImageRgb8 MirrorImage(const ImageRgb8& image);

}  // namespace semloc::detection
