#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "scenes/generator/mesh_builder.h"

namespace semloc::scenes::generator {

// Shorthands used by the asset builders on top of the primitives of mesh_builder.h.

// A box centred at `centre` with extents `size`.
Geometry BoxAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, UvMapping uv = {});

// A box spanning [x0, x1] x [y0, y1] x [z0, z1].
Geometry BoxSpan(double x0, double x1, double y0, double y1, double z0, double z1,
                 UvMapping uv = {});

// The frame of a wall face: origin on the face, x to the right of a viewer facing the wall,
// y up, z along `inward_normal` (horizontal, towards the viewer). Maps 2D outlines drawn in
// wall coordinates (metres right, metres up) onto the wall; extruding along z makes them
// stand proud of the face. Proper rotation, so texture coordinates read unmirrored.
Eigen::Affine3d WallFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& inward_normal);

// Outline of an arched opening (rectangle with a semicircular top) of `width`, whose arch
// springs at `spring_height`; bottom centre at the origin, counter-clockwise.
std::vector<Eigen::Vector2d> ArchOutline(double width, double spring_height, int arc_segments);

// Outline of the frame around such an opening: a band of `band` metres along the jambs and the
// arch (an upside-down U), counter-clockwise.
std::vector<Eigen::Vector2d> ArchFrameOutline(double width, double spring_height, double band,
                                              int arc_segments);

// A closed cylinder of `radius` between two points.
Geometry Rod(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int segments);

}  // namespace semloc::scenes::generator
