#include "multimodal/image_detector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/validation.h"
#include "multimodal/internal/grid_responses.h"

namespace semloc::multimodal {
namespace {

ImageF32 Crop(const ImageF32& image, int x, int y, int size) {
  ImageF32 out(size, size, 1);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) out.at(u, v) = image.at(x + u, y + v);
  }
  return out;
}

// Patches cut at random from the positives (seed 002: 10 per positive, 4-16 px, from the
// intensity or the gradient image with equal chance).
PatchDictionary DrawDictionary(const std::vector<PatchChannels>& positives, int width, int height,
                               const ImageDetectorOptions& options, std::mt19937_64& rng) {
  const int m = options.context_px;
  PatchDictionary dictionary;
  dictionary.window_width = width;
  dictionary.window_height = height;
  dictionary.mask_size = options.mask_size;
  const int max_side = std::min({options.max_patch_px, width, height});
  const int min_side = std::min(options.min_patch_px, max_side);
  for (const PatchChannels& channels : positives) {
    for (int k = 0; k < options.patches_per_positive; ++k) {
      const int side = std::uniform_int_distribution<int>(min_side, max_side)(rng);
      const int x = std::uniform_int_distribution<int>(0, width - side)(rng);
      const int y = std::uniform_int_distribution<int>(0, height - side)(rng);
      const bool gradient = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
      const ImageF32& source = gradient ? channels.gradient : channels.intensity;
      dictionary.patches.push_back({gradient ? PatchChannel::kGradient : PatchChannel::kIntensity,
                                    Crop(source, m + x, m + y, side), x, y});
    }
  }
  return dictionary;
}

// One row of responses per window (each is the dictionary's window plus `context` on every
// side): the responses of the window at (context, context).
Eigen::MatrixXf WindowFeatures(const std::vector<const PatchChannels*>& windows,
                               const PatchDictionary& dictionary, int context) {
  Eigen::MatrixXf features(static_cast<Eigen::Index>(windows.size()),
                           static_cast<Eigen::Index>(dictionary.patches.size()));
  cv::parallel_for_(cv::Range(0, static_cast<int>(windows.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      const std::vector<ImageF32> responses = PatchResponses(*windows[i], dictionary);
      for (size_t f = 0; f < responses.size(); ++f) {
        features(i, f) = responses[f].at(context, context);
      }
    }
  });
  return features;
}

// The rejection trace of DetectSearch::kCascade from the positives' responses (one row each).
std::vector<double> RejectionTrace(const BoostedClassifier& classifier,
                                   const Eigen::MatrixXf& positives) {
  std::vector<std::vector<double>> kept;
  for (Eigen::Index i = 0; i < positives.rows(); ++i) {
    const Eigen::RowVectorXf row = positives.row(i);
    std::vector<double> sums = classifier.PartialSums(row.data());
    if (2.0 * sums.back() >= kRejectionMinLogOdds) kept.push_back(std::move(sums));
  }
  if (kept.empty()) {
    return std::vector<double>(classifier.num_trees(), -std::numeric_limits<double>::infinity());
  }
  return LeastPartialSums(kept);
}

void CheckWindows(const std::vector<ImageRgb8>& windows, const char* what, int width, int height) {
  for (size_t i = 0; i < windows.size(); ++i) {
    if (windows[i].width != width || windows[i].height != height || windows[i].channels != 3) {
      throw InputError(std::string("ImageDetector::Train: ") + what + "[" + std::to_string(i) +
                       "] is " + std::to_string(windows[i].width) + "x" +
                       std::to_string(windows[i].height) + "x" +
                       std::to_string(windows[i].channels) + "; expected " + std::to_string(width) +
                       "x" + std::to_string(height) + " RGB");
    }
  }
}

}  // namespace

std::string ImageDetectorOptions::Validate() const {
  std::string v;
  const std::string p = "ImageDetectorOptions";
  RequireFinite(v, patches_per_positive >= 1, p, "patches_per_positive", patches_per_positive,
                ">= 1");
  RequireFinite(v, min_patch_px >= 1 && min_patch_px <= max_patch_px, p, "min_patch_px",
                min_patch_px, ">= 1 and <= max_patch_px");
  RequireFinite(v, mask_size >= 1 && mask_size % 2 == 1, p, "mask_size", mask_size, "odd and >= 1");
  RequireFinite(v, first_stage_negatives >= 1, p, "first_stage_negatives", first_stage_negatives,
                ">= 1");
  RequireFinite(v, first_stage_rounds >= 1, p, "first_stage_rounds", first_stage_rounds, ">= 1");
  RequireFinite(v, stride_px >= 1, p, "stride_px", stride_px, ">= 1");
  RequireFinite(v, context_px >= mask_size / 2 + 1, p, "context_px", context_px,
                ">= mask_size / 2 + 1");
  RequireFinite(v, scale_step > 1.0, p, "scale_step", scale_step, "> 1");
  return v + boost.Validate();
}

struct ImageDetector::Scratch {
  std::vector<float> columns;  // num_columns_ arrays of the level's windows, raster order.
  std::vector<const float*> column_of_feature;
  std::vector<double> partial;  // each window's sum of the trees so far.
  std::vector<int> alive;       // the windows still in play, ascending.
  std::vector<unsigned char> marked;
};

ImageDetector::ImageDetector(PatchDictionary dictionary, BoostedClassifier classifier,
                             ImageDetectorOptions options, std::vector<double> rejection_trace)
    : dictionary_(std::move(dictionary)),
      classifier_(std::move(classifier)),
      options_(std::move(options)),
      rejection_trace_(std::move(rejection_trace)) {
  const int trees = classifier_.num_trees();
  column_of_.assign(dictionary_.patches.size(), -1);
  first_tested_.resize(trees);
  bound_.assign(trees + 1, 0.0);
  for (int t = 0; t < trees; ++t) {
    for (int f : classifier_.TreeFeatures(t)) {
      if (column_of_[f] >= 0) continue;
      column_of_[f] = num_columns_++;
      first_tested_[t].push_back(f);
    }
  }
  for (int t = trees - 1; t >= 0; --t) bound_[t] = bound_[t + 1] + classifier_.MaxTreeResponse(t);
}

ImageDetector ImageDetector::Train(const std::vector<ImageRgb8>& positives,
                                   const std::vector<ImageRgb8>& negatives,
                                   const ImageDetectorOptions& options, std::mt19937_64& rng) {
  ThrowIfInvalid(options.Validate());
  if (positives.empty() || negatives.empty()) {
    throw InputError("ImageDetector::Train: " + std::to_string(positives.size()) +
                     " positives and " + std::to_string(negatives.size()) +
                     " negatives: need at least one of each");
  }
  const int padded_width = positives[0].width, padded_height = positives[0].height;
  CheckWindows(positives, "positives", padded_width, padded_height);
  CheckWindows(negatives, "negatives", padded_width, padded_height);
  const int m = options.context_px;
  const int width = padded_width - 2 * m, height = padded_height - 2 * m;
  if (width < options.min_patch_px || height < options.min_patch_px) {
    throw InputError("ImageDetector::Train: windows of " + std::to_string(padded_width) + "x" +
                     std::to_string(padded_height) + " leave " + std::to_string(width) + "x" +
                     std::to_string(height) + " inside their " + std::to_string(m) +
                     " px context: expected at least " + std::to_string(options.min_patch_px) +
                     " px");
  }
  std::vector<PatchChannels> pos, neg;
  for (const ImageRgb8& w : positives) pos.push_back(MakePatchChannels(w));
  for (const ImageRgb8& w : negatives) neg.push_back(MakePatchChannels(w));
  PatchDictionary dictionary = DrawDictionary(pos, width, height, options, rng);

  // Stage 1: every positive and a random subset of the negatives, few rounds.
  std::vector<int> order(neg.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(std::min<size_t>(order.size(), options.first_stage_negatives));
  std::vector<const PatchChannels*> windows;
  std::vector<int> labels;
  for (const PatchChannels& p : pos) {
    windows.push_back(&p);
    labels.push_back(1);
  }
  for (int i : order) {
    windows.push_back(&neg[i]);
    labels.push_back(0);
  }
  BoostOptions first = options.boost;
  first.rounds = options.first_stage_rounds;
  const BoostedClassifier stage1 =
      BoostedClassifier::Train(WindowFeatures(windows, dictionary, m), labels, first);
  // Trim the dictionary to the patches stage 1 used.
  PatchDictionary trimmed = dictionary;
  trimmed.patches.clear();
  for (int f : stage1.UsedFeatures()) trimmed.patches.push_back(dictionary.patches[f]);

  // Stage 2: every example, the trimmed dictionary.
  windows.clear();
  labels.clear();
  for (const PatchChannels& p : pos) {
    windows.push_back(&p);
    labels.push_back(1);
  }
  for (const PatchChannels& n : neg) {
    windows.push_back(&n);
    labels.push_back(0);
  }
  const Eigen::MatrixXf features = WindowFeatures(windows, trimmed, m);
  BoostedClassifier stage2 = BoostedClassifier::Train(features, labels, options.boost);
  std::vector<double> trace = RejectionTrace(stage2, features.topRows(pos.size()));
  return ImageDetector(std::move(trimmed), std::move(stage2), options, std::move(trace));
}

std::vector<double> LeastPartialSums(const std::vector<std::vector<double>>& partial_sums) {
  if (partial_sums.empty()) return {};
  std::vector<double> least = partial_sums[0];
  for (const std::vector<double>& p : partial_sums) {
    if (p.size() != least.size()) {
      throw InputError("LeastPartialSums: sums of " + std::to_string(p.size()) + " and " +
                       std::to_string(least.size()) + " trees; expected one length");
    }
    for (size_t t = 0; t < p.size(); ++t) least[t] = std::min(least[t], p[t]);
  }
  return least;
}

std::vector<float> ImageDetector::WindowResponses(const ImageRgb8& window) const {
  const std::vector<ImageF32> responses = PatchResponses(MakePatchChannels(window), dictionary_);
  std::vector<float> features(responses.size());
  const int m = options_.context_px;
  for (size_t f = 0; f < responses.size(); ++f) features[f] = responses[f].at(m, m);
  return features;
}

std::vector<double> ImageDetector::PartialSums(const ImageRgb8& window) const {
  return classifier_.PartialSums(WindowResponses(window).data());
}

void ImageDetector::SetRejectionTrace(std::vector<double> trace) {
  const bool has_nan =
      std::any_of(trace.begin(), trace.end(), [](double v) { return std::isnan(v); });
  if (static_cast<int>(trace.size()) != classifier_.num_trees() || has_nan) {
    throw InputError("ImageDetector::SetRejectionTrace: " + std::to_string(trace.size()) +
                     " values" + (has_nan ? " with NaN" : "") + "; expected one number per tree (" +
                     std::to_string(classifier_.num_trees()) + ")");
  }
  rejection_trace_ = std::move(trace);
}

double ImageDetector::LogOdds(const ImageRgb8& window) const {
  return classifier_.LogOdds(WindowResponses(window).data());
}

void ImageDetector::ComputeColumn(int feature, WindowStatistics& statistics, int nx, int ny,
                                  Scratch& scratch) const {
  const PatchFeature& f = dictionary_.patches[feature];
  const long n = static_cast<long>(nx) * ny;
  float* column = scratch.columns.data() + column_of_[feature] * n;
  const int stride = options_.stride_px, mask = dictionary_.mask_size;
  const std::vector<int>& alive = scratch.alive;
  // Half the windows or more in play: one block costs less than many small ones.
  if (2 * static_cast<long>(alive.size()) >= n) {
    internal::GridResponses(f, mask, statistics, {stride, 0, 0, nx, ny}, column, 1, nx);
    return;
  }
  // Else bands of kBandRows grid rows, and in each the runs of columns some window in play
  // holds, runs less than kGap apart joined: the mask's reach makes each block 3 px wider on
  // either side than its windows, so tiny blocks would mostly compute their margins.
  constexpr int kBandRows = 8, kGap = 8;
  std::vector<unsigned char>& marked = scratch.marked;
  marked.assign(nx, 0);
  size_t p = 0;
  for (int band = 0; band < ny && p < alive.size(); band += kBandRows) {
    const int band_end = std::min(ny, band + kBandRows);
    int j0 = ny, j1 = -1;
    for (; p < alive.size() && alive[p] < band_end * nx; ++p) {
      marked[alive[p] % nx] = 1;
      j0 = std::min(j0, alive[p] / nx);
      j1 = std::max(j1, alive[p] / nx);
    }
    for (int i = 0; i < nx;) {
      if (!marked[i]) {
        ++i;
        continue;
      }
      int last = i;
      for (int k = i + 1; k < nx && k <= last + kGap; ++k) {
        if (marked[k]) last = k;
      }
      internal::GridResponses(f, mask, statistics, {stride, i, j0, last + 1, j1 + 1}, column, 1,
                              nx);
      std::fill(marked.begin() + i, marked.begin() + last + 1, 0);
      i = last + 1;
    }
  }
}

void ImageDetector::DetectLevel(const PatchChannels& channels, WindowStatistics& statistics,
                                double scale, double min_log_odds, DetectSearch search,
                                double cascade_slack, Scratch& scratch,
                                std::vector<Detection>& out) const {
  const int ww = dictionary_.window_width, wh = dictionary_.window_height;
  const int level_w = channels.intensity.width, level_h = channels.intensity.height;
  if (level_w < ww || level_h < wh) return;
  const int stride = options_.stride_px;
  const int nx = (level_w - ww) / stride + 1, ny = (level_h - wh) / stride + 1;
  const long n = static_cast<long>(nx) * ny;
  if (scratch.columns.size() < static_cast<size_t>(num_columns_ * n)) {
    scratch.columns.resize(num_columns_ * n);
  }
  scratch.column_of_feature.assign(dictionary_.patches.size(), nullptr);
  for (size_t f = 0; f < column_of_.size(); ++f) {
    if (column_of_[f] >= 0)
      scratch.column_of_feature[f] = scratch.columns.data() + column_of_[f] * n;
  }
  std::vector<double>& partial = scratch.partial;
  std::vector<int>& alive = scratch.alive;
  partial.assign(n, 0.0);
  alive.resize(n);
  for (long w = 0; w < n; ++w) alive[w] = static_cast<int>(w);
  // A window whose sum plus bound_[t + 1] is below min_log_odds / 2 cannot reach min_log_odds;
  // the margin keeps rounding in that sum from dropping a window that does.
  constexpr double kMargin = 1e-9;
  for (int t = 0; t < classifier_.num_trees() && !alive.empty(); ++t) {
    for (int f : first_tested_[t]) ComputeColumn(f, statistics, nx, ny, scratch);
    double keep_above = 0.5 * min_log_odds - bound_[t + 1] - kMargin;
    if (search == DetectSearch::kCascade) {
      keep_above = std::max(keep_above, rejection_trace_[t] - 0.5 * cascade_slack);
    }
    size_t kept = 0;
    for (const int w : alive) {
      partial[w] += classifier_.TreeResponse(t, scratch.column_of_feature.data(), w);
      if (partial[w] >= keep_above) alive[kept++] = w;
    }
    alive.resize(kept);
  }
  for (const int w : alive) {
    const double score = 2.0 * partial[w];
    if (score < min_log_odds) continue;
    const int x = (w % nx) * stride, y = (w / nx) * stride;
    Detection d;
    d.box = {static_cast<int>(std::lround(x * scale)), static_cast<int>(std::lround(y * scale)),
             static_cast<int>(std::lround((x + ww) * scale)) - 1,
             static_cast<int>(std::lround((y + wh) * scale)) - 1};
    d.score = score;
    out.push_back(d);
  }
}

std::vector<Detection> ImageDetector::Detect(const ImageRgb8& image, double min_log_odds,
                                             DetectSearch search, double cascade_slack) const {
  return DetectMany({this}, image, min_log_odds, search, cascade_slack)[0];
}

std::vector<std::vector<Detection>> ImageDetector::DetectMany(
    const std::vector<const ImageDetector*>& detectors, const ImageRgb8& image, double min_log_odds,
    DetectSearch search, double cascade_slack) {
  if (!(cascade_slack >= 0.0) || std::isnan(min_log_odds)) {
    throw InputError("ImageDetector::DetectMany: cascade_slack = " + std::to_string(cascade_slack) +
                     ", min_log_odds = " + std::to_string(min_log_odds) +
                     ": expected a slack >= 0 and a threshold that is a number");
  }
  std::vector<std::vector<Detection>> detections(detectors.size());
  if (detectors.empty()) return detections;
  const double step = detectors[0]->options_.scale_step;
  int min_w = image.width + 1, min_h = image.height + 1;
  for (const ImageDetector* d : detectors) {
    if (d->options_.scale_step != step) {
      throw InputError("ImageDetector::DetectMany: scale steps " + std::to_string(step) + " and " +
                       std::to_string(d->options_.scale_step) + "; expected one");
    }
    if (search == DetectSearch::kCascade && d->rejection_trace_.empty()) {
      throw InputError(
          "ImageDetector::DetectMany: the cascade search needs the detector's rejection trace; "
          "this one was read from a file written without it (train it again)");
    }
    min_w = std::min(min_w, d->dictionary_.window_width);
    min_h = std::min(min_h, d->dictionary_.window_height);
  }
  cv::Mat level = cv_bridge::AsMat(image).clone();
  double scale = 1.0;  // image pixels per level pixel.
  Scratch scratch;
  while (level.cols >= min_w && level.rows >= min_h) {
    const PatchChannels channels = MakePatchChannels(cv_bridge::FromMat<std::uint8_t>(level));
    WindowStatistics statistics(channels);
    for (size_t i = 0; i < detectors.size(); ++i) {
      detectors[i]->DetectLevel(channels, statistics, scale, min_log_odds, search, cascade_slack,
                                scratch, detections[i]);
    }
    scale *= step;
    const cv::Size next(static_cast<int>(std::lround(image.width / scale)),
                        static_cast<int>(std::lround(image.height / scale)));
    if (next.width < min_w || next.height < min_h) break;
    cv::resize(cv_bridge::AsMat(image), level, next, 0, 0, cv::INTER_AREA);
  }
  return detections;
}

void ImageDetector::Save(const std::string& path) const {
  cv::FileStorage fs;
  if (!fs.open(path, cv::FileStorage::WRITE)) throw std::runtime_error("cannot write " + path);
  fs << "format"
     << "semloc-image-detector/1";
  fs << "window_width" << dictionary_.window_width << "window_height" << dictionary_.window_height
     << "mask_size" << dictionary_.mask_size;
  fs << "context_px" << options_.context_px << "stride_px" << options_.stride_px << "scale_step"
     << options_.scale_step;
  fs << "patches"
     << "[";
  for (const PatchFeature& p : dictionary_.patches) {
    fs << "{"
       << "gradient" << (p.channel == PatchChannel::kGradient ? 1 : 0) << "x" << p.offset_x << "y"
       << p.offset_y << "patch" << cv_bridge::AsMat(p.patch) << "}";
  }
  fs << "]";
  fs << "classifier"
     << "{";
  classifier_.Write(fs);
  fs << "}";
  if (!rejection_trace_.empty()) {
    // FileStorage writes doubles in full precision; -infinity as -.Inf.
    fs << "rejection_trace" << rejection_trace_;
  }
  fs.release();
}

ImageDetector ImageDetector::Load(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path + ": cannot be opened: no such file");
  }
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot be read as an image detector (" + e.msg + ")");
  }
  if (!fs.isOpened()) throw InputError(path + ": cannot be opened");
  if (static_cast<std::string>(fs["format"]) != "semloc-image-detector/1") {
    throw InputError(path + ": format = " + static_cast<std::string>(fs["format"]) +
                     ": expected semloc-image-detector/1");
  }
  PatchDictionary dictionary;
  ImageDetectorOptions options;
  dictionary.window_width = static_cast<int>(fs["window_width"]);
  dictionary.window_height = static_cast<int>(fs["window_height"]);
  dictionary.mask_size = static_cast<int>(fs["mask_size"]);
  options.mask_size = dictionary.mask_size;
  options.context_px = static_cast<int>(fs["context_px"]);
  options.stride_px = static_cast<int>(fs["stride_px"]);
  options.scale_step = static_cast<double>(fs["scale_step"]);
  for (const cv::FileNode& node : fs["patches"]) {
    cv::Mat patch;
    node["patch"] >> patch;
    if (patch.type() != CV_32FC1) throw InputError(path + ": a patch is not one float channel");
    dictionary.patches.push_back({static_cast<int>(node["gradient"]) == 1
                                      ? PatchChannel::kGradient
                                      : PatchChannel::kIntensity,
                                  cv_bridge::FromMat<float>(patch), static_cast<int>(node["x"]),
                                  static_cast<int>(node["y"])});
  }
  const std::string problems = dictionary.Validate() + options.Validate();
  if (!problems.empty() || dictionary.patches.empty()) {
    throw InputError(
        path + ": invalid detector: " + (problems.empty() ? std::string("no patches") : problems));
  }
  BoostedClassifier classifier =
      BoostedClassifier::Read(fs["classifier"], static_cast<int>(dictionary.patches.size()), path);
  std::vector<double> trace;
  if (!fs["rejection_trace"].empty()) {
    fs["rejection_trace"] >> trace;
    if (static_cast<int>(trace.size()) != classifier.num_trees()) {
      throw InputError(path + ": rejection_trace has " + std::to_string(trace.size()) +
                       " values; expected one per tree (" + std::to_string(classifier.num_trees()) +
                       ")");
    }
  }
  return ImageDetector(std::move(dictionary), std::move(classifier), options, std::move(trace));
}

}  // namespace semloc::multimodal
