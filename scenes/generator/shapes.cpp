#include "scenes/generator/shapes.h"

#include <cmath>
#include <numbers>

namespace semloc::scenes::generator {

using Eigen::Vector2d;
using Eigen::Vector3d;

Geometry BoxAt(const Vector3d& centre, const Vector3d& size, UvMapping uv) {
  return Box(centre - size / 2, centre + size / 2, uv);
}

Geometry BoxSpan(double x0, double x1, double y0, double y1, double z0, double z1, UvMapping uv) {
  return Box(Vector3d(x0, y0, z0), Vector3d(x1, y1, z1), uv);
}

Eigen::Affine3d WallFrame(const Vector3d& origin, const Vector3d& inward_normal) {
  const Vector3d n = inward_normal.normalized();
  const Vector3d up = Vector3d::UnitZ();
  Eigen::Matrix3d r;
  r.col(0) = up.cross(n);
  r.col(1) = up;
  r.col(2) = n;
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = r;
  t.translation() = origin;
  return t;
}

std::vector<Vector2d> ArchOutline(double width, double spring_height, int arc_segments) {
  const double r = width / 2;
  std::vector<Vector2d> out = {{-r, 0.0}, {r, 0.0}};
  for (int i = 0; i <= arc_segments; ++i) {
    const double a = std::numbers::pi * i / arc_segments;
    out.emplace_back(r * std::cos(a), spring_height + r * std::sin(a));
  }
  return out;
}

std::vector<Vector2d> ArchFrameOutline(double width, double spring_height, double band,
                                       int arc_segments) {
  const double r = width / 2, outer = r + band;
  std::vector<Vector2d> out = {{-outer, 0.0}, {-r, 0.0}};
  for (int i = arc_segments; i >= 0; --i) {  // Inner arc, left to right over the top.
    const double a = std::numbers::pi * i / arc_segments;
    out.emplace_back(r * std::cos(a), spring_height + r * std::sin(a));
  }
  out.emplace_back(r, 0.0);
  out.emplace_back(outer, 0.0);
  for (int i = 0; i <= arc_segments; ++i) {  // Outer arc, right to left.
    const double a = std::numbers::pi * i / arc_segments;
    out.emplace_back(outer * std::cos(a), spring_height + outer * std::sin(a));
  }
  return out;
}

Geometry Rod(const Vector3d& from, const Vector3d& to, double radius, int segments) {
  const Vector3d axis = to - from;
  const double length = axis.norm();
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translation() = from;
  t.linear() =
      Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis / length).toRotationMatrix();
  return Transformed(Cylinder(radius, 0.0, length, segments), t);
}

}  // namespace semloc::scenes::generator
