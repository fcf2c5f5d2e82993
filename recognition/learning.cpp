#include "recognition/learning.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <set>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"
#include "recognition/internal/matching.h"

namespace semloc::recognition {
namespace {

using internal::Correspondence;

// A CFCM while it is learned: parts link to library entries (one raw descriptor each) that
// k-means turns into words at the end.
struct LearningCfcm {
  Cfcm cfcm;  // parts' `word` holds the entry index until k-means.
  std::vector<PartPose> poses;
  std::vector<int> sightings;  // per part: the views whose centres its centre averages.
};

struct LearningState {
  int dim = 0;
  std::vector<float> entries;  // raw descriptors, dim each.
  std::vector<LearningCfcm> cfcms;

  int AddEntry(const float* descriptor) {
    entries.insert(entries.end(), descriptor, descriptor + dim);
    return static_cast<int>(entries.size() / dim) - 1;
  }
  void AddPart(LearningCfcm& model, const PartPose& pose, int entry, double centre_x,
               double centre_y) {
    model.cfcm.parts.push_back(
        {pose, entry, static_cast<float>(centre_x), static_cast<float>(centre_y)});
    model.poses.push_back(pose);
    model.sightings.push_back(1);
  }
};

cv::Mat DescriptorRows(const float* data, int rows, int dim) {
  return cv::Mat(rows, dim, CV_32F, const_cast<float*>(data));
}

// Pairs between the view's features and the parts of the class's CFCMs (Lowe's ratio test),
// `cfcm` indexing `candidates`.
std::vector<Correspondence> MatchView(const LocalFeatures& features, const LearningState& state,
                                      const std::vector<int>& candidates, double ratio) {
  std::vector<Correspondence> pairs;
  const cv::Mat query = DescriptorRows(features.descriptors.data(), features.size(), state.dim);
  for (int k = 0; k < static_cast<int>(candidates.size()); ++k) {
    const Cfcm& model = state.cfcms[candidates[k]].cfcm;
    if (model.parts.size() < 2) continue;
    cv::Mat train(static_cast<int>(model.parts.size()), state.dim, CV_32F);
    for (int p = 0; p < train.rows; ++p) {
      const float* entry =
          state.entries.data() + static_cast<size_t>(model.parts[p].word) * state.dim;
      std::copy(entry, entry + state.dim, train.ptr<float>(p));
    }
    cv::BFMatcher matcher(cv::NORM_L2);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(query, train, knn, 2);
    for (const auto& m : knn) {
      if (m.size() == 2 && m[0].distance < ratio * m[1].distance) {
        pairs.push_back({k, m[0].trainIdx, m[0].queryIdx});
      }
    }
  }
  return pairs;
}

// The mean of k values and `value`, from the mean of the k; NaN (unknown) in either stays NaN.
float RunningMean(float mean, double value, double k) {
  return static_cast<float>((k * mean + value) / (k + 1.0));
}

struct BestFit {
  int candidate = -1;
  internal::VerifiedSimilarity fit;
  std::vector<Correspondence> matches;
};

BestFit FindBestFit(const LocalFeatures& features, const LearningState& state,
                    const std::vector<int>& candidates, const TrainingView& view,
                    const LearningOptions& options) {
  BestFit best;
  const std::vector<Correspondence> pairs = MatchView(features, state, candidates, options.ratio);
  if (static_cast<int>(pairs.size()) < options.min_pairs) return best;
  std::vector<std::vector<PartPose>> model_poses;
  std::vector<internal::ModelFrame> frames;
  for (int c : candidates) {
    const LearningCfcm& model = state.cfcms[c];
    model_poses.push_back(model.poses);
    frames.push_back({model.cfcm.centre_x, model.cfcm.centre_y,
                      static_cast<double>(std::max(view.rgb.width, view.rgb.height))});
  }
  internal::HoughOptions hough;
  hough.min_votes = options.min_pairs;
  const auto hypotheses = internal::HoughVote(pairs, model_poses, frames, features.poses, hough);
  constexpr int kHypothesesTried = 4;
  for (int h = 0; h < std::min<int>(kHypothesesTried, hypotheses.size()); ++h) {
    std::vector<PartPose> from, to;
    for (const Correspondence& c : hypotheses[h].matches) {
      from.push_back(model_poses[c.cfcm][c.model]);
      to.push_back(features.poses[c.scene]);
    }
    auto fit = internal::FitSimilarity(from, to, options.fit_threshold_px, options.min_pairs);
    if (fit && (best.candidate < 0 || fit->inliers.size() > best.fit.inliers.size())) {
      best.candidate = hypotheses[h].cfcm;
      best.fit = std::move(*fit);
      best.matches = hypotheses[h].matches;
    }
  }
  return best;
}

// Case 3: the view's parts that matched nothing join the CFCM, mapped into its frame. The
// CFCM's object centre becomes the mean of its views' centres mapped into its frame, so a
// recognition from a viewpoint between two merged views is not biased towards the first
// (semloc's choice; the paper keeps one centre per CFCM without saying which).
void MergeIntoCfcm(const LocalFeatures& features, const BestFit& best,
                   const std::set<int>& matched_scene, const TrainingView& view,
                   LearningState& state, LearningCfcm& model) {
  const internal::Similarity& t = best.fit.transform;
  const double c = std::cos(-t.angle) / t.scale;
  const double s = std::sin(-t.angle) / t.scale;
  const double vx = view.centre_x - t.tx;
  const double vy = view.centre_y - t.ty;
  const double k = static_cast<double>(model.cfcm.views.size());
  const double centre_x = c * vx - s * vy;
  const double centre_y = s * vx + c * vy;
  model.cfcm.centre_x = RunningMean(model.cfcm.centre_x, centre_x, k);
  model.cfcm.centre_y = RunningMean(model.cfcm.centre_y, centre_y, k);
  std::set<int> seen;
  for (int i : best.fit.inliers) seen.insert(best.matches[i].model);
  for (int part : seen) {
    ModelPart& p = model.cfcm.parts[part];
    const double n = model.sightings[part]++;
    p.centre_x = RunningMean(p.centre_x, centre_x, n);
    p.centre_y = RunningMean(p.centre_y, centre_y, n);
  }
  // The horizon as the row, in the model frame, of the view's horizon point below its centre.
  const double hy = view.horizon_y - t.ty;
  const double horizon = s * vx + c * hy;
  model.cfcm.horizon_y = RunningMean(model.cfcm.horizon_y, horizon, k);
  // The view shows the model t.scale times larger, so at t.scale times less range.
  const double range = view.range_m * t.scale;
  model.cfcm.range_m = RunningMean(model.cfcm.range_m, range, k);
  for (int j = 0; j < features.size(); ++j) {
    if (matched_scene.count(j) != 0) continue;
    const PartPose& p = features.poses[j];
    const double x = p.x - t.tx;
    const double y = p.y - t.ty;
    const PartPose mapped{static_cast<float>(c * x - s * y), static_cast<float>(s * x + c * y),
                          static_cast<float>(p.size / t.scale),
                          static_cast<float>(WrapAngle(p.orientation - t.angle))};
    state.AddPart(model, mapped, state.AddEntry(features.descriptor(j)), centre_x, centre_y);
  }
  model.cfcm.views.push_back(view.view_id);
}

// The k-means library: every entry becomes the word of its cluster (rows unit length).
void BuildLibrary(LearningState& state, const LearningOptions& options, ObjectDatabase& db) {
  const int n = static_cast<int>(state.entries.size() / state.dim);
  const int k = std::clamp(static_cast<int>(std::ceil(options.word_fraction * n)), 1, n);
  std::vector<int> labels(n);
  cv::Mat centres;
  if (k == n) {
    for (int i = 0; i < n; ++i) labels[i] = i;
    centres = DescriptorRows(state.entries.data(), n, state.dim).clone();
  } else {
    // cv::kmeans draws its initial centres from the calling thread's cv::theRNG(); seeding it
    // here, right before, makes the library a function of options.seed.
    cv::theRNG() = cv::RNG(options.seed);
    cv::Mat label_mat;
    cv::kmeans(DescriptorRows(state.entries.data(), n, state.dim), k, label_mat,
               cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.kmeans_iterations, 0.0), 1,
               cv::KMEANS_RANDOM_CENTERS, centres);
    for (int i = 0; i < n; ++i) labels[i] = label_mat.at<int>(i);
  }
  for (int r = 0; r < centres.rows; ++r) {
    cv::Mat row = centres.row(r);
    if (cv::norm(row) > 0.0) cv::normalize(row, row);
  }
  db.library.assign(centres.ptr<float>(), centres.ptr<float>() + centres.total());
  for (LearningCfcm& model : state.cfcms) {
    for (ModelPart& part : model.cfcm.parts) part.word = labels[part.word];
    db.cfcms.push_back(std::move(model.cfcm));
  }
  db.stats.parts_after = k;
}

}  // namespace

std::string LearningOptions::Validate() const {
  std::string v;
  const std::string p = "LearningOptions";
  RequireFinite(v, min_pairs >= 2, p, "min_pairs", min_pairs, ">= 2");
  RequireFinite(v, max_mean_error_px > 0.0, p, "max_mean_error_px", max_mean_error_px,
                "> 0 (pixels)");
  RequireFinite(v, ratio > 0.0 && ratio <= 1.0, p, "ratio", ratio, "in (0, 1]");
  RequireFinite(v, fit_threshold_px > 0.0, p, "fit_threshold_px", fit_threshold_px, "> 0 (pixels)");
  RequireFinite(v, word_fraction > 0.0 && word_fraction <= 1.0, p, "word_fraction", word_fraction,
                "in (0, 1]");
  RequireFinite(v, kmeans_iterations >= 1, p, "kmeans_iterations", kmeans_iterations, ">= 1");
  return v;
}

ObjectDatabase LearnObjectDatabase(const std::vector<TrainingView>& views,
                                   const FeatureExtractor& extractor,
                                   const LearningOptions& options) {
  ThrowIfInvalid(options.Validate());
  LearningState state;
  state.dim = extractor.dim();
  ObjectDatabase db;
  db.extractor = extractor.kind();
  db.dim = extractor.dim();
  for (const TrainingView& view : views) {
    if (view.class_id < 1) {
      throw InputError("training view " + std::to_string(view.view_id) +
                       ": class_id = " + std::to_string(view.class_id) + "; must be >= 1");
    }
    const LocalFeatures features = extractor.Extract(view.rgb, &view.mask);
    ++db.stats.images_before;
    db.stats.parts_before += features.size();
    if (features.size() == 0) continue;
    std::vector<int> candidates;
    for (int c = 0; c < static_cast<int>(state.cfcms.size()); ++c) {
      if (state.cfcms[c].cfcm.class_id == view.class_id) candidates.push_back(c);
    }
    const BestFit best = FindBestFit(features, state, candidates, view, options);
    std::set<int> matched_scene;
    for (int i : best.fit.inliers) matched_scene.insert(best.matches[i].scene);
    if (best.candidate >= 0 && best.fit.mean_residual_px <= options.max_mean_error_px) {
      ++db.stats.case3;
      MergeIntoCfcm(features, best, matched_scene, view, state,
                    state.cfcms[candidates[best.candidate]]);
      continue;
    }
    LearningCfcm model;
    model.cfcm.class_id = view.class_id;
    model.cfcm.views = {view.view_id};
    model.cfcm.centre_x = view.centre_x;
    model.cfcm.centre_y = view.centre_y;
    model.cfcm.horizon_y = view.horizon_y;
    model.cfcm.range_m = view.range_m;
    std::vector<int> shared(features.size(), -1);
    if (best.candidate >= 0) {
      ++db.stats.case2;
      const LearningCfcm& other = state.cfcms[candidates[best.candidate]];
      for (int i : best.fit.inliers) {
        shared[best.matches[i].scene] = other.cfcm.parts[best.matches[i].model].word;
      }
    } else {
      ++db.stats.case1;
    }
    for (int j = 0; j < features.size(); ++j) {
      const int entry = shared[j] >= 0 ? shared[j] : state.AddEntry(features.descriptor(j));
      state.AddPart(model, features.poses[j], entry, view.centre_x, view.centre_y);
    }
    state.cfcms.push_back(std::move(model));
  }
  if (state.entries.empty()) {
    throw InputError("learning: no training view yielded a feature (" +
                     std::to_string(views.size()) + " views); expected textured, unmasked objects");
  }
  db.stats.images_after = static_cast<int>(state.cfcms.size());
  BuildLibrary(state, options, db);
  return db;
}

}  // namespace semloc::recognition
