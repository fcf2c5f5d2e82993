#pragma once

#include <vector>

#include "multimodal/features_3d.h"

namespace semloc::multimodal {

// One scored window of one image.
struct Detection {
  int image = 0;  // index of the image (view) it was found in.
  PixelBox box;
  double score = 0.0;  // higher is more confident (a probability or log-odds).
};

// Intersection over union of two inclusive pixel boxes, in [0, 1] (0 if either is empty): the
// overlap measure of every ">50 % overlap" here (seed 002 does not say which it uses).
double Overlap(const PixelBox& a, const PixelBox& b);

// Greedy non-maximum suppression per image: detections in descending score (ties: the earlier
// one), each kept unless it overlaps an already kept one of its image by more than
// `max_overlap`. Deterministic.
std::vector<Detection> NonMaximumSuppression(std::vector<Detection> detections, double max_overlap);

// A labelled object.
struct LabelledBox {
  int image = 0;
  PixelBox box;
};

struct PrPoint {
  double threshold = 0.0;  // score of the last detection taken.
  double precision = 0.0;
  double recall = 0.0;
};

struct PrCurve {
  std::vector<PrPoint> points;  // one per detection, in descending score.
  double max_f1 = 0.0;          // max over the points of 2 P R / (P + R); 0 without any.
  int labelled = 0;             // objects to find.
};

// Precision and recall of `detections` (one class) against `truth`: taking detections in
// descending score, one is a true positive if it overlaps a not yet matched labelled box of its
// image by more than `min_overlap` (the best such), else a false positive, unless it overlaps
// an `ignored` box (an object not sought, e.g. too small or hidden: PASCAL VOC's "difficult")
// by more than min_overlap, when it is left out of the curve.
PrCurve PrecisionRecall(std::vector<Detection> detections, const std::vector<LabelledBox>& truth,
                        double min_overlap = 0.5, const std::vector<LabelledBox>& ignored = {});

}  // namespace semloc::multimodal
