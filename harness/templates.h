#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/panorama_camera.h"
#include "detection/soft_detector.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Options of CutTemplates (`semloc templates`).
struct TemplateCutOptions {
  // The exemplar is rendered from this far in front of the instance (metres, > 0), at camera
  // height, looking at it. Seed 000 used hand-picked photographs. Pyramid levels 1, 0.75 and 0.5
  // match objects at template size from 14, 10.5 and 7 m; farther ones (up to detect-eval's 20 m)
  // are at most 30 % smaller, which the block histograms absorb.
  // Chosen on the station's held-out frames: docs/detection.md.
  double distance_m = 14.0;
  // Background kept around the instance's pixel box (pixels, >= 0). 0: with a mask the
  // background does not count anyway, and the detector crops a template to its central whole
  // blocks, so a margin only pushes object pixels out of the crop.
  // Chosen on the station's held-out frames: docs/detection.md.
  int margin_px = 0;
  // Give each template the instance's mask from the render (SoftTemplate::mask), so blocks of
  // background around and behind the exemplar do not count.
  bool mask = true;

  std::string Validate() const;
};

// One exemplar per landmark class of `scene` (seed 000 V-A: a single example each), cut from a
// clean (undegraded) panorama of `camera`'s size rendered distance_m from the class's first
// instance that can be seen whole (in front, diagonally or from the side, whichever shows it
// largest): the pixel box of the instance with a margin, and its mask if options.mask. Class ids
// follow the scene's. Throws InputError if a class has no instance or none of its instances is
// visible from in front; std::runtime_error for rendering failures.
std::vector<detection::SoftTemplate> CutTemplates(const scenes::SceneDescription& scene,
                                                  const PanoramaCamera& camera,
                                                  const TemplateCutOptions& options = {});

// Writes each template as DIR/<class>.png (8-bit RGB, its mask as alpha), creating DIR.
void WriteTemplates(const std::vector<detection::SoftTemplate>& templates,
                    const std::filesystem::path& dir);

}  // namespace semloc::harness
