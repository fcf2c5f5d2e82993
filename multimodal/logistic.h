#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace semloc::multimodal {

// Options of FitLogistic: seed 002's multi-modal detector (eq. 12) is a binary logistic model
// fitted "using Newton's method so as to maximize the log-likelihood of the training set" with
// l2 regularization.
struct LogisticOptions {
  // Weight of the l2 penalty (l2 / 2) |theta|^2 on the standardized features' weights (the
  // bias is not penalized); >= 0. Seed 002 chooses it by cross-validation.
  double l2 = 1e-2;
  int max_iterations = 50;  // Newton steps, >= 1.
  // Stop when no weight changes by more than this (in standardized units); > 0.
  double tolerance = 1e-10;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// P(o | f) = q(theta . f + bias), q the logistic function (eq. 12). Features are standardized
// inside (the fit's column means and scales), so theta and bias below are in raw units.
struct LogisticModel {
  Eigen::VectorXd theta;  // one weight per feature, raw units.
  double bias = 0.0;
  int iterations = 0;      // Newton steps taken.
  bool converged = false;  // stopped by the tolerance.

  double Probability(const Eigen::VectorXd& features) const;
  double LogOdds(const Eigen::VectorXd& features) const;
};

// Fits the model to the rows of `features` (one example per row) with labels 0 or 1, by
// Newton's method on the penalized log-likelihood: each step solves (X^T W X + l2 I) d = grad
// (LDLT), X the standardized features with a column of ones. Hand-written: OpenCV's
// ml::LogisticRegression fits by gradient descent, not Newton's method. Throws InputError for
// invalid options, mismatched sizes, labels other than 0/1, non-finite features, or a set
// without both labels.
LogisticModel FitLogistic(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                          const LogisticOptions& options = {});

// Seed 002 sec. 5: the l2 weight "chosen by cross-validation on the training set". Of
// `candidates` (each >= 0), the weight whose models, fitted with `base` on all folds but one,
// give the highest log-likelihood on the fold left out, summed over folds. fold[i] is example
// i's fold, in [0, number of folds) (e.g. by scene, not by frame). Folds whose training part
// lacks a label are skipped. Throws InputError for mismatched sizes, no candidates, a negative
// candidate, or no usable fold.
double ChooseL2ByCrossValidation(const Eigen::MatrixXd& features, const std::vector<int>& labels,
                                 const std::vector<int>& fold,
                                 const std::vector<double>& candidates,
                                 const LogisticOptions& base = {});

}  // namespace semloc::multimodal
