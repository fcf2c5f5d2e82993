#include "multimodal/boosting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <set>

#include "core/error.h"
#include "core/validation.h"

namespace semloc::multimodal {

// The weak trees read out of OpenCV's model once: its predict() wraps every sample in a Mat and
// walks generic (categorical, surrogate, missing-value) code, several microseconds a call, which
// the sliding window pays hundreds of thousands of times per image. A node is a leaf when
// feature < 0.
struct FlatNode {
  int feature = -1;
  float threshold = 0.0f;
  bool inversed = false;  // OpenCV's Split::inversed: go right when value <= threshold.
  int left = -1, right = -1;
  double value = 0.0;  // the leaf's response.
};

struct BoostedClassifier::Impl {
  cv::Ptr<cv::ml::Boost> boost;
  std::vector<FlatNode> nodes;
  std::vector<int> roots;
};

namespace {

void Flatten(BoostedClassifier::Impl& impl) {
  const std::vector<cv::ml::DTrees::Node>& nodes = impl.boost->getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = impl.boost->getSplits();
  impl.nodes.resize(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    FlatNode& f = impl.nodes[i];
    f.value = nodes[i].value;
    f.left = nodes[i].left;
    f.right = nodes[i].right;
    if (nodes[i].split >= 0) {
      const cv::ml::DTrees::Split& split = splits[nodes[i].split];
      f.feature = split.varIdx;
      f.threshold = split.c;
      f.inversed = split.inversed;
    }
  }
  impl.roots = impl.boost->getRoots();
}

}  // namespace

std::string BoostOptions::Validate() const {
  std::string v;
  const std::string p = "BoostOptions";
  RequireFinite(v, rounds >= 1, p, "rounds", rounds, ">= 1");
  RequireFinite(v, depth >= 1, p, "depth", depth, ">= 1");
  RequireFinite(v, weight_trim_rate >= 0.0 && weight_trim_rate <= 1.0, p, "weight_trim_rate",
                weight_trim_rate, "0 or in (0, 1]");
  return v;
}

BoostedClassifier::BoostedClassifier(std::unique_ptr<Impl> impl, int num_features)
    : impl_(std::move(impl)), num_features_(num_features) {}
BoostedClassifier::BoostedClassifier(BoostedClassifier&&) noexcept = default;
BoostedClassifier& BoostedClassifier::operator=(BoostedClassifier&&) noexcept = default;
BoostedClassifier::~BoostedClassifier() = default;

BoostedClassifier BoostedClassifier::Train(const Eigen::MatrixXf& features,
                                           const std::vector<int>& labels,
                                           const BoostOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (static_cast<Eigen::Index>(labels.size()) != features.rows() || features.cols() < 1) {
    throw InputError("BoostedClassifier::Train: " + std::to_string(features.rows()) + "x" +
                     std::to_string(features.cols()) + " features for " +
                     std::to_string(labels.size()) + " labels");
  }
  int positives = 0;
  cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32S);
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0 && labels[i] != 1) {
      throw InputError("BoostedClassifier::Train: label " + std::to_string(i) + " = " +
                       std::to_string(labels[i]) + ": must be 0 or 1");
    }
    positives += labels[i];
    responses.at<int>(static_cast<int>(i)) = labels[i];
  }
  if (positives == 0 || positives == static_cast<int>(labels.size())) {
    throw InputError("BoostedClassifier::Train: " + std::to_string(positives) + " positives of " +
                     std::to_string(labels.size()) + " examples: need both labels");
  }
  // OpenCV wants row-major samples; Eigen's default is column-major.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = features;
  const cv::Mat samples(static_cast<int>(rows.rows()), static_cast<int>(rows.cols()), CV_32F,
                        const_cast<float*>(rows.data()));
  auto impl = std::make_unique<Impl>();
  impl->boost = cv::ml::Boost::create();
  impl->boost->setBoostType(cv::ml::Boost::GENTLE);
  impl->boost->setWeakCount(options.rounds);
  impl->boost->setMaxDepth(options.depth);
  impl->boost->setWeightTrimRate(options.weight_trim_rate);
  impl->boost->setUseSurrogates(false);
  impl->boost->setCVFolds(0);
  impl->boost->setMinSampleCount(2);
  if (!impl->boost->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses))) {
    throw std::runtime_error("BoostedClassifier::Train: OpenCV's Boost did not train");
  }
  Flatten(*impl);
  return BoostedClassifier(std::move(impl), static_cast<int>(features.cols()));
}

double BoostedClassifier::LogOdds(const float* features) const {
  double sum = 0.0;
  for (int t = 0; t < num_trees(); ++t) sum += TreeResponse(t, features);
  return 2.0 * sum;
}

int BoostedClassifier::num_trees() const { return static_cast<int>(impl_->roots.size()); }

namespace {

// As OpenCV's DTreesImpl::predictTrees for ordered variables without missing values; `feature`
// maps a feature's index to the example's value.
template <class Feature>
double Walk(const std::vector<FlatNode>& nodes, int root, const Feature& feature) {
  int n = root;
  while (nodes[n].feature >= 0) {
    const FlatNode& node = nodes[n];
    const bool left = (feature(node.feature) <= node.threshold) != node.inversed;
    n = left ? node.left : node.right;
  }
  return nodes[n].value;
}

// The nodes of the tree under `root`, depth first.
std::vector<int> TreeNodes(const std::vector<FlatNode>& nodes, int root) {
  std::vector<int> out, stack{root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    out.push_back(n);
    if (nodes[n].feature >= 0) {
      stack.push_back(nodes[n].right);
      stack.push_back(nodes[n].left);
    }
  }
  return out;
}

}  // namespace

double BoostedClassifier::TreeResponse(int tree, const float* features) const {
  return Walk(impl_->nodes, impl_->roots[tree], [features](int f) { return features[f]; });
}

double BoostedClassifier::TreeResponse(int tree, const float* const* columns, long index) const {
  return Walk(impl_->nodes, impl_->roots[tree],
              [columns, index](int f) { return columns[f][index]; });
}

std::vector<double> BoostedClassifier::PartialSums(const float* features) const {
  std::vector<double> sums(num_trees());
  double sum = 0.0;
  for (int t = 0; t < num_trees(); ++t) sums[t] = sum += TreeResponse(t, features);
  return sums;
}

std::vector<int> BoostedClassifier::TreeFeatures(int tree) const {
  std::set<int> used;
  for (int n : TreeNodes(impl_->nodes, impl_->roots[tree])) {
    if (impl_->nodes[n].feature >= 0) used.insert(impl_->nodes[n].feature);
  }
  return {used.begin(), used.end()};
}

double BoostedClassifier::MaxTreeResponse(int tree) const {
  double most = -std::numeric_limits<double>::infinity();
  for (int n : TreeNodes(impl_->nodes, impl_->roots[tree])) {
    if (impl_->nodes[n].feature < 0) most = std::max(most, impl_->nodes[n].value);
  }
  return most;
}

double BoostedClassifier::ReferenceLogOdds(const float* features) const {
  const cv::Mat sample(1, num_features_, CV_32F, const_cast<float*>(features));
  // RAW_OUTPUT alone still returns the class label; with PREDICT_SUM it is the sum of the weak
  // trees' responses F(x), positive for class 1.
  const int flags = static_cast<int>(cv::ml::StatModel::RAW_OUTPUT) |
                    static_cast<int>(cv::ml::DTrees::PREDICT_SUM);
  return 2.0 * impl_->boost->predict(sample, cv::noArray(), flags);
}

double BoostedClassifier::Probability(const float* features) const {
  return 1.0 / (1.0 + std::exp(-LogOdds(features)));
}

void BoostedClassifier::Write(cv::FileStorage& fs) const { impl_->boost->write(fs); }

BoostedClassifier BoostedClassifier::Read(const cv::FileNode& node, int num_features,
                                          const std::string& source) {
  auto impl = std::make_unique<Impl>();
  impl->boost = cv::ml::Boost::create();
  try {
    impl->boost->read(node);
  } catch (const cv::Exception& e) {
    throw InputError(source + ": not a boosted classifier (" + e.msg + ")");
  }
  if (impl->boost->getRoots().empty() || impl->boost->getVarCount() != num_features) {
    throw InputError(source + ": a boosted classifier over " +
                     std::to_string(impl->boost->getVarCount()) + " features with " +
                     std::to_string(impl->boost->getRoots().size()) + " trees; expected " +
                     std::to_string(num_features) + " features and at least one tree");
  }
  Flatten(*impl);
  return BoostedClassifier(std::move(impl), num_features);
}

std::vector<int> BoostedClassifier::UsedFeatures() const {
  std::set<int> used;
  for (const cv::ml::DTrees::Split& split : impl_->boost->getSplits()) used.insert(split.varIdx);
  return {used.begin(), used.end()};
}

}  // namespace semloc::multimodal
