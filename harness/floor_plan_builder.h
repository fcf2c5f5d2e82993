#pragma once

#include <vector>

#include "localization/floor_plan.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Options of BuildFloorPlan.
struct FloorPlanBuildOptions {
  double resolution_m = 0.1;  // cell side, metres, > 0.
  // Height of the horizontal slice through the scene's geometry, metres above the floor; <= 0
  // means the scene's camera height. What crosses the camera's height blocks its view and the
  // robot's body; low furniture (benches) neither hides wall-mounted landmarks nor counts as
  // occupied (the robot's collision check covers it).
  double slice_height_m = 0.0;
  // Occupied cells are grown by this many cells so that a one-cell-thick wall outline stays
  // closed for the half-cell line-of-sight walk and the flood fill; >= 0.
  int dilate_cells = 1;
  // Cells not reachable from the scene's start pose are occupied (inside pillars, outside the
  // hall); off when the start cell itself is occupied.
  bool flood_fill_from_start = true;
  // Occlusion in height (> 0, metres; 0 switches it off): the geometry is also sliced at the
  // middle of every layer of this height from the floor up to 1 m above the highest landmark
  // (at most FloorPlan::kMaxLayers layers), so lines of sight pass over what is lower than
  // them. Without it, everything crossing the camera's height blocks every landmark behind it,
  // also a clock 5.5 m up seen over a pilaster's 1.5 m base.
  double occluder_layer_height_m = 0.25;
};

// The floor plan a localizer uses for uniform initialisation and occlusion (FloorPlan is built
// from core polygons; this is where a scene's geometry becomes them). Approximation: the
// triangles of every structure and distractor mesh (landmarks excluded: they are what is looked
// at) and every box are cut by the plane z = slice height; the cut segments are rasterised into
// a grid of resolution_m, grown by dilate_cells, and everything not reachable from the start
// pose is filled. Thin objects leave one-cell outlines, so occlusion is exact to about one
// cell. The occluder layers are cut the same way (grown, not filled: a line of sight crosses
// an outline anyway) and give 3D lines of sight exact to a cell and a layer. Throws InputError for
// invalid options and std::runtime_error if a mesh cannot be loaded.
localization::FloorPlan BuildFloorPlan(const scenes::SceneDescription& scene,
                                       const FloorPlanBuildOptions& options = {});

}  // namespace semloc::harness
