#include "recognition/recognizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/flann.hpp>
#include <set>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"
#include "recognition/internal/matching.h"

namespace semloc::recognition {
namespace {

using internal::Correspondence;

constexpr unsigned kFlannSeed = 1;

struct Link {
  int cfcm = 0;
  int part = 0;
};

// The panorama with its first `margin` columns repeated past the right edge.
ImageRgb8 ExtendAcrossSeam(const ImageRgb8& rgb, int margin) {
  ImageRgb8 out(rgb.width + margin, rgb.height, 3);
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < out.width; ++u) {
      const int source = u % rgb.width;
      for (int c = 0; c < 3; ++c) out.at(u, v, c) = rgb.at(source, v, c);
    }
  }
  return out;
}

double CircularGap(double a, double b) { return std::abs(WrapAngle(a - b)); }

}  // namespace

struct Recognizer::Impl {
  ObjectDatabase database;
  std::unique_ptr<FeatureExtractor> extractor;
  RecognizerOptions options;
  cv::Mat words;  // a view of database.library.
  std::unique_ptr<cv::flann::Index> index;
  std::vector<std::vector<Link>> links;  // per word.
  std::vector<std::vector<PartPose>> model_poses;
  std::vector<internal::ModelFrame> frames;

  std::vector<Correspondence> Match(const LocalFeatures& features) const;
  std::optional<Recognition> Verify(const internal::Hypothesis& hypothesis,
                                    const LocalFeatures& features, std::set<int>& used,
                                    const PanoramaCamera& camera) const;
};

std::string RecognizerOptions::Validate() const {
  std::string v;
  const std::string p = "RecognizerOptions";
  RequireFinite(v, max_word_distance > 0.0 && max_word_distance <= 2.0, p, "max_word_distance",
                max_word_distance, "in (0, 2] (unit descriptors)");
  RequireFinite(v, min_votes >= 2, p, "min_votes", min_votes, ">= 2");
  RequireFinite(v, min_inliers >= 2, p, "min_inliers", min_inliers, ">= 2");
  RequireFinite(v, inlier_threshold_px > 0.0, p, "inlier_threshold_px", inlier_threshold_px,
                "> 0 (pixels)");
  RequireFinite(v, max_scale >= 1.0, p, "max_scale", max_scale, ">= 1");
  RequireFinite(v, max_tilt >= 0.0, p, "max_tilt", max_tilt, ">= 0 (radians)");
  RequireFinite(v, max_horizon_error_px >= 0.0, p, "max_horizon_error_px", max_horizon_error_px,
                ">= 0 (pixels)");
  RequireFinite(v, horizon_error_fraction >= 0.0, p, "horizon_error_fraction",
                horizon_error_fraction, ">= 0");
  RequireFinite(v, min_separation >= 0.0, p, "min_separation", min_separation, ">= 0 (radians)");
  RequireFinite(v, seam_margin >= 0.0 && seam_margin <= 0.5, p, "seam_margin", seam_margin,
                "in [0, 0.5]");
  RequireFinite(v, flann_checks >= 1, p, "flann_checks", flann_checks, ">= 1");
  return v;
}

Recognizer::Recognizer(ObjectDatabase database, std::unique_ptr<FeatureExtractor> extractor,
                       const RecognizerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(database.Validate(), "object database");
  if (database.num_words() == 0 || database.cfcms.empty()) {
    throw InputError("object database: no objects learned; expected at least one CFCM");
  }
  if (extractor == nullptr || extractor->kind() != database.extractor ||
      extractor->dim() != database.dim) {
    throw InputError("object database: made with extractor " + ToString(database.extractor) +
                     "; the recognizer was given another");
  }
  impl_->database = std::move(database);
  impl_->extractor = std::move(extractor);
  impl_->options = options;
  Impl& m = *impl_;
  m.words = cv::Mat(m.database.num_words(), m.database.dim, CV_32F, m.database.library.data());
  // FLANN's randomized kd-trees draw from std::rand; seeding it through FLANN's own call right
  // before the build makes the trees, and so every search, reproducible.
  cvflann::seed_random(kFlannSeed);
  m.index = std::make_unique<cv::flann::Index>(m.words, cv::flann::KDTreeIndexParams(4));
  m.links.resize(m.database.num_words());
  for (int c = 0; c < static_cast<int>(m.database.cfcms.size()); ++c) {
    const Cfcm& cfcm = m.database.cfcms[c];
    std::vector<PartPose> poses;
    double extent = 8.0;
    for (int p = 0; p < static_cast<int>(cfcm.parts.size()); ++p) {
      const ModelPart& part = cfcm.parts[p];
      m.links[part.word].push_back({c, p});
      poses.push_back(part.pose);
      extent = std::max(extent,
                        2.0 * std::hypot(part.pose.x - cfcm.centre_x, part.pose.y - cfcm.centre_y));
    }
    m.model_poses.push_back(std::move(poses));
    m.frames.push_back({cfcm.centre_x, cfcm.centre_y, extent});
  }
}

Recognizer::~Recognizer() = default;
Recognizer::Recognizer(Recognizer&&) noexcept = default;
Recognizer& Recognizer::operator=(Recognizer&&) noexcept = default;

const ObjectDatabase& Recognizer::database() const { return impl_->database; }
const FeatureExtractor& Recognizer::extractor() const { return *impl_->extractor; }
const RecognizerOptions& Recognizer::options() const { return impl_->options; }

std::vector<Correspondence> Recognizer::Impl::Match(const LocalFeatures& features) const {
  std::vector<Correspondence> pairs;
  if (features.size() == 0) return pairs;
  const cv::Mat query(features.size(), features.dim, CV_32F,
                      const_cast<float*>(features.descriptors.data()));
  cv::Mat indices, distances;
  index->knnSearch(query, indices, distances, 1, cv::flann::SearchParams(options.flann_checks));
  const float max_squared =
      static_cast<float>(options.max_word_distance * options.max_word_distance);
  for (int j = 0; j < features.size(); ++j) {
    const int word = indices.at<int>(j, 0);
    if (word < 0 || distances.at<float>(j, 0) > max_squared) continue;
    for (const Link& link : links[word]) pairs.push_back({link.cfcm, link.part, j});
  }
  return pairs;
}

std::optional<Recognition> Recognizer::Impl::Verify(const internal::Hypothesis& hypothesis,
                                                    const LocalFeatures& features,
                                                    std::set<int>& used,
                                                    const PanoramaCamera& camera) const {
  std::vector<PartPose> from, to;
  std::vector<int> scene_of_pair, pair_of;
  std::set<int> scene_parts;
  for (int m = 0; m < static_cast<int>(hypothesis.matches.size()); ++m) {
    const Correspondence& c = hypothesis.matches[m];
    if (used.count(c.scene) != 0) continue;
    pair_of.push_back(m);
    from.push_back(model_poses[c.cfcm][c.model]);
    to.push_back(features.poses[c.scene]);
    scene_of_pair.push_back(c.scene);
    scene_parts.insert(c.scene);
  }
  if (static_cast<int>(scene_parts.size()) < options.min_votes) return std::nullopt;
  const auto fit =
      internal::FitSimilarity(from, to, options.inlier_threshold_px, options.min_inliers);
  if (!fit) return std::nullopt;
  const double scale = fit->transform.scale;
  if (scale > options.max_scale || scale < 1.0 / options.max_scale) return std::nullopt;
  const double tilt = WrapAngle(fit->transform.angle);
  if (std::abs(tilt) > options.max_tilt) return std::nullopt;
  const Cfcm& cfcm = database.cfcms[hypothesis.cfcm];
  // The centre the inlier parts place, each by the views it was seen in.
  double cx = 0.0, cy = 0.0;
  for (int i : fit->inliers) {
    const ModelPart& part = cfcm.parts[hypothesis.matches[pair_of[i]].model];
    double x = 0.0, y = 0.0;
    fit->transform.Apply(part.centre_x, part.centre_y, x, y);
    cx += x;
    cy += y;
  }
  cx /= static_cast<double>(fit->inliers.size());
  cy /= static_cast<double>(fit->inliers.size());
  double hx = 0.0, hy = std::numeric_limits<double>::quiet_NaN();
  if (std::isfinite(cfcm.horizon_y)) fit->transform.Apply(cfcm.centre_x, cfcm.horizon_y, hx, hy);
  const double horizon_row = camera.YOfElevation(0.0);
  const double horizon_error = hy - horizon_row;
  if (std::abs(horizon_error) >
      options.max_horizon_error_px + options.horizon_error_fraction * std::abs(cy - horizon_row)) {
    return std::nullopt;
  }
  // Each scene part counts once, however many model parts it matched.
  std::set<int> inlier_parts;
  for (int i : fit->inliers) inlier_parts.insert(scene_of_pair[i]);
  if (static_cast<int>(inlier_parts.size()) < options.min_inliers) return std::nullopt;
  Recognition r;
  r.class_id = cfcm.class_id;
  r.cfcm = hypothesis.cfcm;
  r.centre_x = std::fmod(std::fmod(cx, camera.width) + camera.width, camera.width);
  r.centre_y = cy;
  r.bearing = camera.BearingOfX(r.centre_x);
  r.scale = scale;
  r.tilt = tilt;
  r.horizon_error_px = horizon_error;
  r.range_m = cfcm.range_m / scale;
  r.num_inliers = static_cast<int>(inlier_parts.size());
  r.confidence = r.num_inliers / static_cast<double>(r.num_inliers + options.min_inliers);
  double u0 = 1e30, v0 = 1e30, u1 = -1e30, v1 = -1e30;
  for (const PartPose& pose : model_poses[hypothesis.cfcm]) {
    double x = 0.0, y = 0.0;
    fit->transform.Apply(pose.x, pose.y, x, y);
    u0 = std::min(u0, x), u1 = std::max(u1, x), v0 = std::min(v0, y), v1 = std::max(v1, y);
  }
  const auto column = [&](double x) {
    const int u = static_cast<int>(std::floor(x));
    return ((u % camera.width) + camera.width) % camera.width;
  };
  r.box = {column(u0), std::clamp(static_cast<int>(std::floor(v0)), 0, camera.height - 1),
           column(u1), std::clamp(static_cast<int>(std::floor(v1)), 0, camera.height - 1)};
  used.insert(inlier_parts.begin(), inlier_parts.end());
  return r;
}

std::vector<Recognition> Recognizer::Recognize(const ImageRgb8& rgb,
                                               const PanoramaCamera& camera) const {
  if (rgb.width != camera.width || rgb.height != camera.height || rgb.channels != 3) {
    throw InputError("recognition: panorama is " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height) + "x" + std::to_string(rgb.channels) +
                     "; expected the camera's " + std::to_string(camera.width) + "x" +
                     std::to_string(camera.height) + " RGB");
  }
  const Impl& m = *impl_;
  const int margin = static_cast<int>(std::lround(m.options.seam_margin * camera.width));
  const LocalFeatures features =
      m.extractor->Extract(margin > 0 ? ExtendAcrossSeam(rgb, margin) : rgb, nullptr);
  internal::HoughOptions hough;
  hough.min_votes = m.options.min_votes;
  const auto hypotheses =
      internal::HoughVote(m.Match(features), m.model_poses, m.frames, features.poses, hough);
  std::vector<Recognition> found;
  std::set<int> used;
  for (const internal::Hypothesis& h : hypotheses) {
    if (auto r = m.Verify(h, features, used, camera)) found.push_back(*r);
  }
  std::stable_sort(found.begin(), found.end(), [](const Recognition& a, const Recognition& b) {
    return a.num_inliers > b.num_inliers;
  });
  std::vector<Recognition> kept;
  for (const Recognition& r : found) {
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Recognition& k) {
      return k.class_id == r.class_id &&
             CircularGap(k.bearing, r.bearing) < m.options.min_separation;
    });
    if (!duplicate) kept.push_back(r);
  }
  return kept;
}

}  // namespace semloc::recognition
