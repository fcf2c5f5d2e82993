#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace semloc::scenes::generator {

// One corner of a triangle: position (metres), unit normal, texture coordinate ((0, 0) is the
// texture's bottom-left, as in OBJ).
struct Vertex {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
};

// A triangle soup. Invariant: every index of `triangles` is < vertices.size(); triangles are
// wound counter-clockwise seen from the side their vertex normals point to.
struct Geometry {
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 3>> triangles;

  // Appends `other`, re-indexing its triangles.
  void Append(const Geometry& other);
  // Signed volume enclosed by the triangles (positive for a closed, outward-wound surface).
  double SignedVolume() const;
  // Axis-aligned bounds of the vertex positions; empty box if there are none.
  Eigen::AlignedBox3d Bounds() const;
};

// How a box or extrusion maps texture coordinates.
struct UvMapping {
  // 0: every face spans the whole texture (0..1). > 0: texture coordinates are the face's
  // coordinates in metres divided by this tile size, so a texture repeats every tile_m metres.
  double tile_m = 0.0;
};

// Transforms positions by `transform` and normals by its inverse transpose; a mirroring
// transform (negative determinant) also reverses the winding so triangles stay outward.
Geometry Transformed(const Geometry& geometry, const Eigen::Affine3d& transform);

// Convenience transform: translate(xyz) * rotate(yaw about z) * rotate(pitch about y).
Eigen::Affine3d Pose(const Eigen::Vector3d& xyz, double yaw = 0.0, double pitch = 0.0);

// Reverses the winding and normals of every triangle (for surfaces seen from inside).
Geometry Flipped(const Geometry& geometry);

// An axis-aligned closed box between `min` and `max` (flat normals, 12 triangles).
Geometry Box(const Eigen::Vector3d& min, const Eigen::Vector3d& max, UvMapping uv = {});

// A closed box with its +x face beveled: the front `bevel_m` of depth narrows by `bevel_m` on
// each side, like a moulded panel or a rounded appliance front. size = (depth x, width y,
// height z); the back face sits at x = 0, centred on y = 0, bottom at z = 0.
Geometry BeveledPanel(const Eigen::Vector3d& size, double bevel_m);

// A closed surface of revolution about the z axis. `profile` is a polyline of (radius, z)
// points, radius >= 0, usually starting and ending on the axis (radius 0) so the surface is
// closed. Each profile segment gets its own normal (sharp creases between segments) unless
// `smooth` is set, which averages normals at interior profile points (spheres, rounded rims).
// u runs around the axis from +x counter-clockwise; v follows the profile's arc length
// (0..1) unless `v_coords` gives one v per profile point (e.g. to map a label onto the side
// only).
Geometry Lathe(const std::vector<Eigen::Vector2d>& profile, int segments, bool smooth = false,
               const std::vector<double>& v_coords = {});

// A closed cylinder about z from z0 to z1.
Geometry Cylinder(double radius, double z0, double z1, int segments);

// A closed sphere of `radius` centred at the origin.
Geometry Sphere(double radius, int segments, int rings);

// A closed prism: the simple polygon `outline` (x, y; either orientation; no self-crossings)
// extruded along z from z0 to z1. Caps are triangulated by ear clipping, so concave outlines
// such as arch spandrels work.
Geometry Extrusion(const std::vector<Eigen::Vector2d>& outline, double z0, double z1,
                   UvMapping uv = {});

// A closed solid through a sequence of rings (each a closed loop of the same number of 3D
// points, all rings ordered the same way), capped at both ends with triangle fans (so the end
// rings must be convex). Flat normals.
Geometry Loft(const std::vector<std::vector<Eigen::Vector3d>>& rings);

// A flat one-sided quad p0 p1 p2 p3 (counter-clockwise seen from the front), with texture
// coordinates (0,0) (1,0) (1,1) (0,1) at the four corners unless `uvs` is given. Used for
// decals (clock faces, screens, posters) that sit just in front of a closed body.
Geometry Quad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
              const Eigen::Vector3d& p3,
              const std::array<Eigen::Vector2d, 4>& uvs = {
                  Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1),
                  Eigen::Vector2d(0, 1)});

// A flat one-sided disc of `radius` in the plane x = 0 facing +x, centred at the origin, with
// texture coordinates mapping the disc onto the texture's inscribed circle (u to +y... seen
// from the front: u to the viewer's right, v up).
Geometry Disc(double radius, int segments);

// Ear-clipping triangulation of a simple polygon; returns index triples wound like a
// counter-clockwise polygon (the outline is reversed internally if it is clockwise).
std::vector<std::array<int, 3>> TriangulatePolygon(const std::vector<Eigen::Vector2d>& outline);

// Maps every texture coordinate (u, v) in [0, 1]^2 into the sub-rectangle [u0, u1] x [v0, v1]
// of a texture atlas.
Geometry RemapUv(const Geometry& geometry, double u0, double v0, double u1, double v1);

// Signed area of a polygon (positive if counter-clockwise).
double SignedArea(const std::vector<Eigen::Vector2d>& outline);

}  // namespace semloc::scenes::generator
