#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/camera_annotations.h"
#include "core/camera_image.h"
#include "multimodal/features_3d.h"

namespace semloc::multimodal {

// How training windows are cut from annotated camera images (seed 002 sec. 4.1).
struct WindowCutOptions {
  // Positives and negatives are scaled to this many pixels on their smaller side (seed 002:
  // 32); the larger side keeps the class's aspect ratio, `aspect` (width / height).
  int window_px = 32;  // >= 8.
  // Context cut around every window on each side, in window pixels (ImageDetectorOptions'
  // context_px): the cut images are the window size plus 2 context_px; >= 0.
  int context_px = 4;
  // A labelled object becomes a positive when at least this share of it is visible and its box
  // is at least min_box_px on its smaller side.
  double min_visible_fraction = 0.8;  // in [0, 1].
  int min_box_px = 12;                // >= 1.
  // Negatives: boxes of the class's aspect at random positions and sizes (the smaller side
  // between min_box_px and half the image's smaller side) overlapping no labelled box of the
  // class by more than max_negative_overlap (IoU).
  double max_negative_overlap = 0.2;  // in [0, 1).

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// The window size of a class with aspect ratio `aspect` (width / height, > 0): the smaller side
// window_px, the other scaled, rounded.
void WindowSize(double aspect, int window_px, int& width, int& height);

// The labelled boxes of `class_name` that qualify as positives (min_visible_fraction visible,
// min_box_px on the smaller side), in the annotations' order.
std::vector<PixelBox> PositiveBoxes(const CameraAnnotations& annotations,
                                    const std::string& class_name, const WindowCutOptions& options);
// Positives of `class_name` in one image: each qualifying box, grown to the class's aspect around
// its centre and by the context, cut (clamped to the image) and resized to the window size plus
// the context (OpenCV INTER_AREA).
std::vector<ImageRgb8> CutPositives(const CameraImage& image, const CameraAnnotations& annotations,
                                    const std::string& class_name, double aspect,
                                    const WindowCutOptions& options);

// The window of `box` as the detector sees it: grown to `aspect` about its centre, with the
// context, cut (clamped to the image) and resized to the window size plus the context, as
// CutPositives cuts each positive. Throws InputError for invalid options or an empty box.
ImageRgb8 CutWindow(const CameraImage& image, const PixelBox& box, double aspect,
                    const WindowCutOptions& options);

// `count` negatives of `class_name` from one image, drawn with `rng` (at most 50 tries each;
// fewer are returned if the image has no room). Throws InputError for invalid options.
std::vector<ImageRgb8> CutNegatives(const CameraImage& image, const CameraAnnotations& annotations,
                                    const std::string& class_name, double aspect, int count,
                                    const WindowCutOptions& options, std::mt19937_64& rng);

}  // namespace semloc::multimodal
