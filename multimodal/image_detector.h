#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/image.h"
#include "multimodal/boosting.h"
#include "multimodal/evaluation.h"
#include "multimodal/patch_features.h"

namespace semloc::multimodal {

// Options of seed 002's image-only detector (sec. 4.1).
struct ImageDetectorOptions {
  int patches_per_positive = 10;  // dictionary patches cut from each positive, >= 1.
  int min_patch_px = 4;           // square patch sides drawn uniformly in [min, max].
  int max_patch_px = 16;
  int mask_size = 7;  // w_f, odd.
  // Training windows carry this much context on every side (pixels at the window's scale), so
  // that their responses see what a window inside a larger image sees: the mask reaches
  // mask_size / 2 past the window and the Sobel gradient one pixel more. >= mask_size / 2 + 1.
  int context_px = 4;
  // The two stages: boost `first_stage_rounds` rounds on first_stage_negatives of the
  // negatives, trim the dictionary to the patches used, then boost `boost.rounds` rounds on all.
  int first_stage_negatives = 2000;
  int first_stage_rounds = 50;
  BoostOptions boost;
  // Sliding windows: every `stride_px` pixels at each scale; scales shrink the image by
  // `scale_step` per level until it is smaller than a window; the first level is the image.
  int stride_px = 2;         // >= 1 (seed 002 does not say).
  double scale_step = 1.25;  // > 1 (seed 002 does not say).

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// How Detect drops windows before their last tree.
enum class DetectSearch {
  // Only windows whose sum plus the most the remaining trees can give is below the threshold:
  // the same detections as summing every tree over every window.
  kExact,
  // Also, after tree t, windows whose sum is below the least sum after tree t of the training
  // positives the whole classifier scores at or above kRejectionMinLogOdds (the rejection
  // trace; Zhang and Viola 2007's "direct backward pruning"). Faster; a window that would
  // score above the threshold can be dropped. For thresholds >= kRejectionMinLogOdds.
  kCascade,
};

// The positives the rejection trace keeps: f^2d >= log(0.001 / 0.999), seed 002's candidates.
inline constexpr double kRejectionMinLogOdds = -6.906754778648554;

// The least value after each tree over several windows' PartialSums (all of one length), or
// empty when there are none: a rejection trace from windows chosen by the caller.
std::vector<double> LeastPartialSums(const std::vector<std::vector<double>>& partial_sums);

// A trained image-only detector for one class: its patch dictionary and boosted classifier over
// the dictionary's responses in a window of the training size.
class ImageDetector {
 public:
  // Trains on windows already cut and scaled to one size (seed 002: 32 px on the smaller side)
  // plus context_px on every side: positives and negatives, RGB, all of the same width and
  // height (the detector's window is that less 2 context_px). Patches are drawn with `rng` from
  // the window without its context. Throws InputError for invalid options, no positives or
  // negatives, windows of different sizes, or windows too small for their context.
  static ImageDetector Train(const std::vector<ImageRgb8>& positives,
                             const std::vector<ImageRgb8>& negatives,
                             const ImageDetectorOptions& options, std::mt19937_64& rng);

  // f^2d (eq. 4) of one window of the training size, with its context (as Train's windows).
  double LogOdds(const ImageRgb8& window) const;
  // The same window's sums of trees 0 .. t for every tree t (half log-odds; the last is
  // LogOdds / 2): what the rejection trace is made of.
  std::vector<double> PartialSums(const ImageRgb8& window) const;
  // Replaces the rejection trace (one value per tree, as rejection_trace()), e.g. with the
  // LeastPartialSums of windows the search finds on objects in views. Throws
  // InputError for a trace of another length or with NaN.
  void SetRejectionTrace(std::vector<double> trace);
  // Every window position at every scale with f^2d >= min_log_odds, as boxes in the image's
  // pixels with score f^2d (image index 0), not suppressed, in raster order per level. The trees
  // are summed one at a time over the windows still in play, and a window leaves once its sum
  // plus the most the remaining trees can give is below min_log_odds; a patch's responses are
  // computed only where windows still in play read them. The scores are LogOdds' own, bit for
  // bit: the search skips only windows that could not reach min_log_odds. kCascade drops more
  // (DetectSearch): windows more than cascade_slack (log-odds, >= 0) below the rejection trace
  // (as f^2d, twice the trace); throws InputError if the detector has no rejection trace, for a
  // negative slack or a NaN threshold.
  std::vector<Detection> Detect(const ImageRgb8& image, double min_log_odds,
                                DetectSearch search = DetectSearch::kExact,
                                double cascade_slack = 0.0) const;
  // Detect for several detectors on one image, sharing each pyramid level's channels and window
  // statistics: result[i] is detectors[i]->Detect(image, min_log_odds). The detectors must share
  // scale_step (throws InputError otherwise).
  static std::vector<std::vector<Detection>> DetectMany(
      const std::vector<const ImageDetector*>& detectors, const ImageRgb8& image,
      double min_log_odds, DetectSearch search = DetectSearch::kExact, double cascade_slack = 0.0);

  const PatchDictionary& dictionary() const { return dictionary_; }
  const BoostedClassifier& classifier() const { return classifier_; }
  // After tree t, the least sum of trees 0 .. t (half log-odds) of the training positives with
  // f^2d >= kRejectionMinLogOdds; -infinity where none is. Empty for a detector read from a
  // file written without it.
  const std::vector<double>& rejection_trace() const { return rejection_trace_; }

  // Writes the detector (options, dictionary, trees) as an OpenCV FileStorage file (.yml or
  // .yml.gz). Throws std::runtime_error if it cannot be written.
  void Save(const std::string& path) const;
  // Reads a file Save wrote. Throws InputError naming the file if it is missing or malformed.
  static ImageDetector Load(const std::string& path);

 private:
  struct Scratch;  // the search's buffers, reused over the levels of one image.
  ImageDetector(PatchDictionary dictionary, BoostedClassifier classifier,
                ImageDetectorOptions options, std::vector<double> rejection_trace);
  // The windows of one pyramid level (image pixels per level pixel: scale) into `out`.
  void DetectLevel(const PatchChannels& channels, WindowStatistics& statistics, double scale,
                   double min_log_odds, DetectSearch search, double cascade_slack, Scratch& scratch,
                   std::vector<Detection>& out) const;
  // The dictionary's responses of one window with its context (as Train's windows).
  std::vector<float> WindowResponses(const ImageRgb8& window) const;
  // Fills the column of dictionary entry `feature` for (at least) the windows in `alive`.
  void ComputeColumn(int feature, WindowStatistics& statistics, int nx, int ny,
                     Scratch& scratch) const;
  PatchDictionary dictionary_;
  BoostedClassifier classifier_;
  ImageDetectorOptions options_;
  // The search's plan, from the trees: the dictionary entries each tree is the first to test,
  // each entry's column in the scratch (-1: no tree tests it) and bound_[t], the most trees
  // t, t + 1, ... can add to a window's sum.
  std::vector<std::vector<int>> first_tested_;
  std::vector<int> column_of_;
  int num_columns_ = 0;
  std::vector<double> bound_;
  std::vector<double> rejection_trace_;
};

}  // namespace semloc::multimodal
