#include "recognition/internal/matching.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <set>
#include <tuple>

#include "core/angles.h"

namespace semloc::recognition::internal {
namespace {

// Octaves per scale bin: 11 bins of half an octave span scale ratios 2^-2.75 .. 2^2.75.
constexpr double kOctavesPerScaleBin = 0.5;

using BinKey = std::tuple<int, int, int, int, int>;  // cfcm, scale, orientation, x, y.

// The two nearest integer bins of a continuous bin coordinate and their shares.
void TwoNearest(double position, int& lower, double& upper_share) {
  const double shifted = position - 0.5;
  lower = static_cast<int>(std::floor(shifted));
  upper_share = shifted - lower;
}

}  // namespace

void Similarity::Apply(double x, double y, double& out_x, double& out_y) const {
  const double c = scale * std::cos(angle);
  const double s = scale * std::sin(angle);
  out_x = c * x - s * y + tx;
  out_y = s * x + c * y + ty;
}

std::vector<Hypothesis> HoughVote(const std::vector<Correspondence>& correspondences,
                                  const std::vector<std::vector<PartPose>>& model_poses,
                                  const std::vector<ModelFrame>& frames,
                                  const std::vector<PartPose>& scene, const HoughOptions& options) {
  std::map<BinKey, std::vector<int>> bins;
  const int half_scale = options.scale_bins / 2;
  for (int i = 0; i < static_cast<int>(correspondences.size()); ++i) {
    const Correspondence& c = correspondences[i];
    const PartPose& m = model_poses[c.cfcm][c.model];
    const PartPose& s = scene[c.scene];
    const ModelFrame& frame = frames[c.cfcm];
    const double scale = s.size / m.size;
    const double angle = WrapAngle(s.orientation - m.orientation);
    // Where this pair puts the object's centre in the scene.
    const double dx = frame.centre_x - m.x;
    const double dy = frame.centre_y - m.y;
    const double cx = s.x + scale * (std::cos(angle) * dx - std::sin(angle) * dy);
    const double cy = s.y + scale * (std::sin(angle) * dx + std::cos(angle) * dy);
    const double scale_position = std::log2(scale) / kOctavesPerScaleBin + half_scale + 0.5;
    const double orientation_position = (angle + kPi) / kTwoPi * options.orientation_bins;
    int s0 = 0, o0 = 0;
    double s_share = 0.0, o_share = 0.0;
    TwoNearest(scale_position, s0, s_share);
    TwoNearest(orientation_position, o0, o_share);
    for (int ds = 0; ds < 2; ++ds) {
      const int scale_bin = s0 + ds;
      if (scale_bin < 0 || scale_bin >= options.scale_bins) continue;
      const double bin_scale = std::exp2((scale_bin - half_scale) * kOctavesPerScaleBin);
      const double cell = std::max(1.0, options.location_bin_fraction * frame.extent * bin_scale);
      int x0 = 0, y0 = 0;
      double x_share = 0.0, y_share = 0.0;
      TwoNearest(cx / cell, x0, x_share);
      TwoNearest(cy / cell, y0, y_share);
      for (int d_o = 0; d_o < 2; ++d_o) {
        const int orientation_bin =
            (o0 + d_o + options.orientation_bins) % options.orientation_bins;
        for (int dxb = 0; dxb < 2; ++dxb) {
          for (int dyb = 0; dyb < 2; ++dyb) {
            bins[{c.cfcm, scale_bin, orientation_bin, x0 + dxb, y0 + dyb}].push_back(i);
          }
        }
      }
    }
  }
  struct Scored {
    int votes;
    BinKey key;
    const std::vector<int>* members;
  };
  std::vector<Scored> accepted;
  for (const auto& [key, members] : bins) {
    std::set<int> distinct;
    for (int i : members) distinct.insert(correspondences[i].scene);
    const int votes = static_cast<int>(distinct.size());
    if (votes >= options.min_votes) accepted.push_back({votes, key, &members});
  }
  std::sort(accepted.begin(), accepted.end(), [](const Scored& a, const Scored& b) {
    return a.votes != b.votes ? a.votes > b.votes : a.key < b.key;
  });
  std::vector<Hypothesis> hypotheses;
  for (const Scored& bin : accepted) {
    Hypothesis h;
    h.cfcm = std::get<0>(bin.key);
    for (int i : *bin.members) h.matches.push_back(correspondences[i]);
    hypotheses.push_back(std::move(h));
  }
  return hypotheses;
}

std::optional<VerifiedSimilarity> FitSimilarity(const std::vector<PartPose>& model,
                                                const std::vector<PartPose>& scene,
                                                double threshold_px, int min_inliers) {
  const int n = static_cast<int>(model.size());
  if (n < std::max(2, min_inliers)) return std::nullopt;
  std::vector<cv::Point2f> from, to;
  for (int i = 0; i < n; ++i) {
    from.emplace_back(model[i].x, model[i].y);
    to.emplace_back(scene[i].x, scene[i].y);
  }
  std::vector<std::uint8_t> mask;
  const cv::Mat a =
      cv::estimateAffinePartial2D(from, to, mask, cv::RANSAC, threshold_px, 2000, 0.995, 10);
  if (a.empty()) return std::nullopt;
  VerifiedSimilarity result;
  const double a00 = a.at<double>(0, 0);
  const double a10 = a.at<double>(1, 0);
  result.transform = {std::hypot(a00, a10), std::atan2(a10, a00), a.at<double>(0, 2),
                      a.at<double>(1, 2)};
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    double x = 0.0, y = 0.0;
    result.transform.Apply(from[i].x, from[i].y, x, y);
    const double residual = std::hypot(x - to[i].x, y - to[i].y);
    if (residual <= threshold_px) {
      result.inliers.push_back(i);
      total += residual;
    }
  }
  if (static_cast<int>(result.inliers.size()) < min_inliers) return std::nullopt;
  result.mean_residual_px = total / result.inliers.size();
  return result;
}

}  // namespace semloc::recognition::internal
