#include "multimodal/logistic.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/validation.h"

namespace semloc::multimodal {
namespace {

double Logistic(double s) {
  return s >= 0 ? 1.0 / (1.0 + std::exp(-s)) : std::exp(s) / (1.0 + std::exp(s));
}

void CheckInputs(const Eigen::MatrixXd& features, const std::vector<int>& labels) {
  if (static_cast<Eigen::Index>(labels.size()) != features.rows()) {
    throw InputError("FitLogistic: " + std::to_string(features.rows()) + " examples but " +
                     std::to_string(labels.size()) + " labels");
  }
  if (!features.allFinite()) throw InputError("FitLogistic: a feature is not finite");
  int positives = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0 && labels[i] != 1) {
      throw InputError("FitLogistic: label " + std::to_string(i) + " = " +
                       std::to_string(labels[i]) + ": must be 0 or 1");
    }
    positives += labels[i];
  }
  if (positives == 0 || positives == static_cast<int>(labels.size())) {
    throw InputError("FitLogistic: " + std::to_string(positives) + " positives of " +
                     std::to_string(labels.size()) + " examples: need both labels");
  }
}

}  // namespace

std::string LogisticOptions::Validate() const {
  std::string v;
  const std::string p = "LogisticOptions";
  RequireFinite(v, l2 >= 0.0, p, "l2", l2, ">= 0");
  RequireFinite(v, max_iterations >= 1, p, "max_iterations", max_iterations, ">= 1");
  RequireFinite(v, tolerance > 0.0, p, "tolerance", tolerance, "> 0");
  return v;
}

double LogisticModel::LogOdds(const Eigen::VectorXd& features) const {
  return theta.dot(features) + bias;
}

double LogisticModel::Probability(const Eigen::VectorXd& features) const {
  return Logistic(LogOdds(features));
}

LogisticModel FitLogistic(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                          const LogisticOptions& options) {
  ThrowIfInvalid(options.Validate());
  CheckInputs(features, labels);
  const Eigen::Index n = features.rows(), d = features.cols();
  // Standardized columns (constant ones keep scale 1), then a column of ones for the bias.
  const Eigen::RowVectorXd mean = features.colwise().mean();
  Eigen::RowVectorXd scale =
      ((features.rowwise() - mean).array().square().colwise().sum() / n).sqrt().matrix();
  for (Eigen::Index j = 0; j < d; ++j) {
    if (!(scale[j] > 1e-12)) scale[j] = 1.0;
  }
  Eigen::MatrixXd x(n, d + 1);
  x.leftCols(d) = ((features.rowwise() - mean).array().rowwise() / scale.array()).matrix();
  x.col(d).setOnes();
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) y[i] = labels[i];
  Eigen::VectorXd w = Eigen::VectorXd::Zero(d + 1);
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(d + 1, options.l2);
  penalty[d] = 0.0;  // the bias is not penalized.
  LogisticModel model;
  for (int step = 0; step < options.max_iterations; ++step) {
    const Eigen::VectorXd s = x * w;
    Eigen::VectorXd p(n), weight(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      p[i] = Logistic(s[i]);
      weight[i] = std::max(p[i] * (1.0 - p[i]), 1e-12);
    }
    const Eigen::VectorXd gradient = x.transpose() * (y - p) - penalty.cwiseProduct(w);
    Eigen::MatrixXd hessian = x.transpose() * weight.asDiagonal() * x;
    hessian.diagonal() += penalty;
    const Eigen::VectorXd delta = hessian.ldlt().solve(gradient);
    w += delta;
    model.iterations = step + 1;
    if (delta.cwiseAbs().maxCoeff() < options.tolerance) {
      model.converged = true;
      break;
    }
  }
  // Back to raw units: theta_raw = w / scale, bias = w_bias - sum w mean / scale.
  model.theta = (w.head(d).array() / scale.transpose().array()).matrix();
  model.bias = w[d] - model.theta.dot(mean.transpose());
  return model;
}

double ChooseL2ByCrossValidation(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                                 const std::vector<int>& fold,
                                 const std::vector<double>& candidates,
                                 const LogisticOptions& base) {
  if (fold.size() != labels.size() || static_cast<Eigen::Index>(labels.size()) != features.rows()) {
    throw InputError("ChooseL2ByCrossValidation: " + std::to_string(features.rows()) +
                     " examples, " + std::to_string(labels.size()) + " labels and " +
                     std::to_string(fold.size()) + " fold ids");
  }
  if (candidates.empty()) throw InputError("ChooseL2ByCrossValidation: no candidate weights");
  for (double c : candidates) {
    if (!(c >= 0.0)) {
      throw InputError("ChooseL2ByCrossValidation: candidate l2 = " + std::to_string(c) +
                       ": must be >= 0");
    }
  }
  const int folds = fold.empty() ? 0 : *std::max_element(fold.begin(), fold.end()) + 1;
  double best_l2 = candidates.front();
  double best_likelihood = -std::numeric_limits<double>::infinity();
  bool any_fold = false;
  for (double l2 : candidates) {
    double likelihood = 0.0;
    for (int k = 0; k < folds; ++k) {
      std::vector<int> train, test;
      int positives = 0;
      for (size_t i = 0; i < fold.size(); ++i) {
        if (fold[i] == k) {
          test.push_back(static_cast<int>(i));
        } else {
          train.push_back(static_cast<int>(i));
          positives += labels[i];
        }
      }
      if (test.empty() || positives == 0 || positives == static_cast<int>(train.size())) continue;
      any_fold = true;
      Eigen::MatrixXd x(static_cast<Eigen::Index>(train.size()), features.cols());
      std::vector<int> y;
      for (size_t r = 0; r < train.size(); ++r) {
        x.row(static_cast<Eigen::Index>(r)) = features.row(train[r]);
        y.push_back(labels[train[r]]);
      }
      LogisticOptions options = base;
      options.l2 = l2;
      const LogisticModel model = FitLogistic(x, y, options);
      for (int i : test) {
        const double p =
            std::clamp(model.Probability(features.row(i).transpose()), 1e-12, 1.0 - 1e-12);
        likelihood += labels[i] == 1 ? std::log(p) : std::log(1.0 - p);
      }
    }
    if (likelihood > best_likelihood) {
      best_likelihood = likelihood;
      best_l2 = l2;
    }
  }
  if (!any_fold) {
    throw InputError("ChooseL2ByCrossValidation: no fold leaves both labels to train on");
  }
  return best_l2;
}

}  // namespace semloc::multimodal
