#pragma once

#include "localization/floor_plan.h"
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
};

// The floor plan a localizer uses for uniform initialisation and occlusion (FloorPlan is built
// from core polygons; this is where a scene's geometry becomes them). Approximation: the
// triangles of every structure and distractor mesh (landmarks excluded: they are what is looked
// at) and every box are cut by the plane z = slice height; the cut segments are rasterised into
// a grid of resolution_m, grown by dilate_cells, and everything not reachable from the start
// pose is filled. Thin objects leave one-cell outlines, so occlusion is exact to about one
// cell; nothing below or above the slice counts. Throws InputError for invalid options and
// std::runtime_error if a mesh cannot be loaded.
localization::FloorPlan BuildFloorPlan(const scenes::SceneDescription& scene,
                                       const FloorPlanBuildOptions& options = {});

}  // namespace semloc::harness
