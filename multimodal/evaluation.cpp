#include "multimodal/evaluation.h"

#include <algorithm>

namespace semloc::multimodal {
namespace {

long Area(const PixelBox& b) {
  if (b.u1 < b.u0 || b.v1 < b.v0) return 0;
  return static_cast<long>(b.u1 - b.u0 + 1) * (b.v1 - b.v0 + 1);
}

void SortByScore(std::vector<Detection>& detections) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
}

}  // namespace

double Overlap(const PixelBox& a, const PixelBox& b) {
  const PixelBox inter{std::max(a.u0, b.u0), std::max(a.v0, b.v0), std::min(a.u1, b.u1),
                       std::min(a.v1, b.v1)};
  const long i = Area(inter);
  const long u = Area(a) + Area(b) - i;
  return u <= 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(u);
}

std::vector<Detection> NonMaximumSuppression(std::vector<Detection> detections,
                                             double max_overlap) {
  SortByScore(detections);
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return k.image == d.image && Overlap(k.box, d.box) > max_overlap;
    });
    if (!suppressed) kept.push_back(d);
  }
  return kept;
}

PrCurve PrecisionRecall(std::vector<Detection> detections, const std::vector<LabelledBox>& truth,
                        double min_overlap, const std::vector<LabelledBox>& ignored) {
  SortByScore(detections);
  PrCurve curve;
  curve.labelled = static_cast<int>(truth.size());
  std::vector<bool> matched(truth.size(), false);
  int true_positives = 0, counted = 0;
  for (size_t k = 0; k < detections.size(); ++k) {
    const Detection& d = detections[k];
    int best = -1;
    double best_overlap = min_overlap;
    for (size_t t = 0; t < truth.size(); ++t) {
      if (matched[t] || truth[t].image != d.image) continue;
      const double o = Overlap(d.box, truth[t].box);
      if (o > best_overlap) {
        best_overlap = o;
        best = static_cast<int>(t);
      }
    }
    if (best >= 0) {
      matched[best] = true;
      ++true_positives;
    } else if (std::any_of(ignored.begin(), ignored.end(), [&](const LabelledBox& i) {
                 return i.image == d.image && Overlap(d.box, i.box) > min_overlap;
               })) {
      continue;  // on an object not sought: neither found nor a false alarm.
    }
    ++counted;
    PrPoint p;
    p.threshold = d.score;
    p.precision = static_cast<double>(true_positives) / static_cast<double>(counted);
    p.recall = truth.empty() ? 0.0 : static_cast<double>(true_positives) / truth.size();
    if (p.precision + p.recall > 0.0) {
      curve.max_f1 = std::max(curve.max_f1, 2 * p.precision * p.recall / (p.precision + p.recall));
    }
    curve.points.push_back(p);
  }
  return curve;
}

}  // namespace semloc::multimodal
