#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace cv {
class FileStorage;
class FileNode;
}  // namespace cv

namespace semloc::multimodal {

// Options of the image-only classifier: seed 002's "gentle-boost classifier over two-split
// decision stumps" (sec. 4.1), OpenCV's ml::Boost with Boost::GENTLE.
struct BoostOptions {
  int rounds = 50;  // weak learners, >= 1 (the paper's first stage: 50).
  int depth = 2;    // of each weak tree: 2 splits on a path ("two-split stumps"); >= 1.
  // OpenCV's weight trimming: each round uses the examples holding this share of the weight;
  // 0 or in (0, 1]. Deterministic either way.
  double weight_trim_rate = 0.95;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// A trained GentleBoost classifier over a fixed-length feature vector (one patch response per
// dictionary entry). GentleBoost's sum of weak responses F(x) estimates half the log-odds
// (Friedman, Hastie and Tibshirani 2000), so LogOdds is 2 F(x): seed 002's f^2d (eq. 4).
// Immutable after training; predicting is thread-safe.
class BoostedClassifier {
 public:
  struct Impl;  // the OpenCV model and its trees read out for fast prediction.

  // Trains on the rows of `features` (one example per row, float32 responses) with labels 0 or
  // 1. Throws InputError for invalid options, mismatched sizes, labels other than 0/1, or a set
  // without both labels.
  static BoostedClassifier Train(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                                 const BoostOptions& options = {});

  BoostedClassifier(BoostedClassifier&&) noexcept;
  BoostedClassifier& operator=(BoostedClassifier&&) noexcept;
  ~BoostedClassifier();

  // log(P / (1 - P)) of the example `features` (its length is num_features()).
  double LogOdds(const float* features) const;
  double Probability(const float* features) const;
  // LogOdds through OpenCV's own predict (slower): the reference LogOdds is checked against.
  double ReferenceLogOdds(const float* features) const;
  int num_features() const { return num_features_; }
  // Writes the trees into the open map node of `fs` (OpenCV's own format); Read takes that
  // node back and throws InputError naming `source` if it is not a model over num_features.
  void Write(cv::FileStorage& fs) const;
  static BoostedClassifier Read(const cv::FileNode& node, int num_features,
                                const std::string& source);

  // The features some split of some weak tree tests, ascending: what the dictionary is trimmed
  // to after the first stage.
  std::vector<int> UsedFeatures() const;

  // The weak trees one at a time, for evaluation in stages (a window can be dropped once its
  // partial sum plus the most the remaining trees can add is below a threshold).
  // LogOdds(x) = 2 * sum over t < num_trees() of TreeResponse(t, x), summed in that order.
  int num_trees() const;
  // The features tree `tree` tests, ascending; `tree` in [0, num_trees()).
  std::vector<int> TreeFeatures(int tree) const;
  // The leaf value tree `tree` gives the example (half log-odds units).
  double TreeResponse(int tree, const float* features) const;
  // The same for an example stored one array per feature: its feature f is columns[f][index].
  // Only the tree's own features are read.
  double TreeResponse(int tree, const float* const* columns, long index) const;
  // The sums of trees 0 .. t for every tree t, in LogOdds' order (the last is LogOdds / 2).
  std::vector<double> PartialSums(const float* features) const;
  // The largest leaf value of tree `tree`: no example gets more from it.
  double MaxTreeResponse(int tree) const;

 private:
  explicit BoostedClassifier(std::unique_ptr<Impl> impl, int num_features);
  std::unique_ptr<Impl> impl_;
  int num_features_ = 0;
};

}  // namespace semloc::multimodal
