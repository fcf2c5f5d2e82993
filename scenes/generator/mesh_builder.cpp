#include "scenes/generator/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace semloc::scenes::generator {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

void AddFlatTriangle(Geometry& g, const Vector3d& p0, const Vector3d& p1, const Vector3d& p2,
                     const Vector2d& t0, const Vector2d& t1, const Vector2d& t2) {
  const Vector3d cross = (p1 - p0).cross(p2 - p0);
  const double norm = cross.norm();
  if (norm < 1e-12) return;  // Degenerate: contributes no area, only trouble for normals.
  const Vector3d n = cross / norm;
  const int base = static_cast<int>(g.vertices.size());
  g.vertices.push_back({p0, n, t0});
  g.vertices.push_back({p1, n, t1});
  g.vertices.push_back({p2, n, t2});
  g.triangles.push_back({base, base + 1, base + 2});
}

// p0..p3 counter-clockwise seen from outside.
void AddFlatQuad(Geometry& g, const Vector3d& p0, const Vector3d& p1, const Vector3d& p2,
                 const Vector3d& p3, const Vector2d& t0, const Vector2d& t1, const Vector2d& t2,
                 const Vector2d& t3) {
  AddFlatTriangle(g, p0, p1, p2, t0, t1, t2);
  AddFlatTriangle(g, p0, p2, p3, t0, t2, t3);
}

// Closed primitives are built with consistent winding; this fixes the global sign so the
// surface faces outward whichever way the caller ordered its outline or rings.
Geometry OrientedOutward(Geometry g) {
  if (g.SignedVolume() < 0.0) return Flipped(g);
  return g;
}

bool PointInTriangle(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  auto cross = [](const Vector2d& o, const Vector2d& u, const Vector2d& v) {
    return (u.x() - o.x()) * (v.y() - o.y()) - (u.y() - o.y()) * (v.x() - o.x());
  };
  const double d1 = cross(a, b, p);
  const double d2 = cross(b, c, p);
  const double d3 = cross(c, a, p);
  return d1 >= -1e-12 && d2 >= -1e-12 && d3 >= -1e-12;
}

}  // namespace

void Geometry::Append(const Geometry& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

double Geometry::SignedVolume() const {
  double volume = 0.0;
  for (const auto& t : triangles) {
    volume += vertices[t[0]].position.dot(vertices[t[1]].position.cross(vertices[t[2]].position));
  }
  return volume / 6.0;
}

Eigen::AlignedBox3d Geometry::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v.position);
  return box;
}

Geometry Transformed(const Geometry& geometry, const Eigen::Affine3d& transform) {
  Geometry out = geometry;
  const Eigen::Matrix3d normal_matrix = transform.linear().inverse().transpose();
  for (auto& v : out.vertices) {
    v.position = transform * v.position;
    v.normal = (normal_matrix * v.normal).normalized();
  }
  if (transform.linear().determinant() < 0.0) {
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

Eigen::Affine3d Pose(const Eigen::Vector3d& xyz, double yaw, double pitch) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(xyz);
  t.rotate(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()));
  t.rotate(Eigen::AngleAxisd(pitch, Vector3d::UnitY()));
  return t;
}

Geometry Flipped(const Geometry& geometry) {
  Geometry out = geometry;
  for (auto& v : out.vertices) v.normal = -v.normal;
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

Geometry Box(const Vector3d& min, const Vector3d& max, UvMapping uv) {
  Geometry g;
  auto c = [&](int i, int j, int k) {
    return Vector3d(i ? max.x() : min.x(), j ? max.y() : min.y(), k ? max.z() : min.z());
  };
  // Each face: four corners counter-clockwise from outside, and the two world axes (signed)
  // that its texture u and v follow so that textures read upright from outside.
  struct Face {
    std::array<std::array<int, 3>, 4> corners;
    Vector3d u_axis, v_axis;
  };
  const std::array<Face, 6> faces = {{
      {{{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}, Vector3d::UnitY(), Vector3d::UnitZ()},
      {{{{0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}}}, -Vector3d::UnitY(), Vector3d::UnitZ()},
      {{{{1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}}}, -Vector3d::UnitX(), Vector3d::UnitZ()},
      {{{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}, Vector3d::UnitX(), Vector3d::UnitZ()},
      {{{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}, Vector3d::UnitX(), Vector3d::UnitY()},
      {{{{0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}}}, Vector3d::UnitX(), -Vector3d::UnitY()},
  }};
  const std::array<Vector2d, 4> unit = {Vector2d(0, 0), Vector2d(1, 0), Vector2d(1, 1),
                                        Vector2d(0, 1)};
  for (const Face& f : faces) {
    std::array<Vector3d, 4> p;
    std::array<Vector2d, 4> t;
    for (int i = 0; i < 4; ++i) {
      p[i] = c(f.corners[i][0], f.corners[i][1], f.corners[i][2]);
      t[i] =
          uv.tile_m > 0.0 ? Vector2d(p[i].dot(f.u_axis), p[i].dot(f.v_axis)) / uv.tile_m : unit[i];
    }
    AddFlatQuad(g, p[0], p[1], p[2], p[3], t[0], t[1], t[2], t[3]);
  }
  return g;
}

Geometry BeveledPanel(const Vector3d& size, double bevel_m) {
  const double d = size.x(), hw = size.y() / 2, h = size.z(), b = bevel_m;
  auto ring = [&](double x, double inset) {
    return std::vector<Vector3d>{Vector3d(x, -hw + inset, inset), Vector3d(x, hw - inset, inset),
                                 Vector3d(x, hw - inset, h - inset),
                                 Vector3d(x, -hw + inset, h - inset)};
  };
  return Loft({ring(0.0, 0.0), ring(d - b, 0.0), ring(d, b)});
}

Geometry Lathe(const std::vector<Vector2d>& profile, int segments, bool smooth,
               const std::vector<double>& v_coords) {
  Geometry g;
  const int n = static_cast<int>(profile.size());
  std::vector<Vector2d> seg_normal(n > 1 ? n - 1 : 0, Vector2d::Zero());
  std::vector<double> cumulative(n, 0.0);
  for (int k = 0; k + 1 < n; ++k) {
    const Vector2d d = profile[k + 1] - profile[k];
    cumulative[k + 1] = cumulative[k] + d.norm();
    if (d.norm() > 1e-12) seg_normal[k] = Vector2d(d.y(), -d.x()).normalized();
  }
  const double total = cumulative.back() > 0 ? cumulative.back() : 1.0;
  auto point_normal = [&](int k, int seg) {
    if (!smooth) return seg_normal[seg];
    Vector2d sum = seg_normal[seg];
    if (k == seg && k > 0) sum += seg_normal[k - 1];
    if (k == seg + 1 && k + 1 < n) sum += seg_normal[k];
    return sum.norm() > 1e-12 ? Vector2d(sum.normalized()) : seg_normal[seg];
  };
  for (int k = 0; k + 1 < n; ++k) {
    if (seg_normal[k].isZero()) continue;
    const int base = static_cast<int>(g.vertices.size());
    for (int end = 0; end < 2; ++end) {
      const int pk = k + end;
      const Vector2d n2 = point_normal(pk, k);
      for (int j = 0; j <= segments; ++j) {
        const double theta = 2.0 * std::numbers::pi * j / segments;
        const double c = std::cos(theta), s = std::sin(theta);
        Vertex v;
        v.position = Vector3d(profile[pk].x() * c, profile[pk].x() * s, profile[pk].y());
        v.normal = Vector3d(n2.x() * c, n2.x() * s, n2.y());
        v.uv = Vector2d(static_cast<double>(j) / segments,
                        v_coords.empty() ? cumulative[pk] / total : v_coords[pk]);
        g.vertices.push_back(v);
      }
    }
    const bool start_on_axis = profile[k].x() < 1e-12;
    const bool end_on_axis = profile[k + 1].x() < 1e-12;
    for (int j = 0; j < segments; ++j) {
      const int a = base + j, b = base + j + 1;
      const int d = base + segments + 1 + j, c = d + 1;
      if (!start_on_axis) g.triangles.push_back({a, b, c});
      if (!end_on_axis) g.triangles.push_back({a, c, d});
    }
  }
  return OrientedOutward(std::move(g));
}

Geometry Cylinder(double radius, double z0, double z1, int segments) {
  return Lathe({{0, z0}, {radius, z0}, {radius, z1}, {0, z1}}, segments);
}

Geometry Sphere(double radius, int segments, int rings) {
  std::vector<Vector2d> profile;
  for (int i = 0; i <= rings; ++i) {
    const double phi = -std::numbers::pi / 2 + std::numbers::pi * i / rings;
    profile.emplace_back(i == 0 || i == rings ? 0.0 : radius * std::cos(phi),
                         radius * std::sin(phi));
  }
  return Lathe(profile, segments, /*smooth=*/true);
}

Geometry RemapUv(const Geometry& geometry, double u0, double v0, double u1, double v1) {
  Geometry out = geometry;
  for (auto& v : out.vertices) {
    v.uv = Vector2d(u0 + (u1 - u0) * std::clamp(v.uv.x(), 0.0, 1.0),
                    v0 + (v1 - v0) * std::clamp(v.uv.y(), 0.0, 1.0));
  }
  return out;
}

double SignedArea(const std::vector<Vector2d>& outline) {
  double area = 0.0;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vector2d& a = outline[i];
    const Vector2d& b = outline[(i + 1) % outline.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area / 2.0;
}

std::vector<std::array<int, 3>> TriangulatePolygon(const std::vector<Vector2d>& outline) {
  std::vector<int> remaining(outline.size());
  for (size_t i = 0; i < outline.size(); ++i) remaining[i] = static_cast<int>(i);
  const bool ccw = SignedArea(outline) > 0.0;
  if (!ccw) std::reverse(remaining.begin(), remaining.end());
  std::vector<std::array<int, 3>> triangles;
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    bool clipped = false;
    for (int i = 0; i < m; ++i) {
      const int ia = remaining[(i + m - 1) % m], ib = remaining[i], ic = remaining[(i + 1) % m];
      const Vector2d &a = outline[ia], &b = outline[ib], &c = outline[ic];
      const double turn = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
      if (turn <= 1e-12) continue;  // Reflex or collinear corner: not an ear.
      bool contains = false;
      for (int other : remaining) {
        if (other == ia || other == ib || other == ic) continue;
        if (outline[other] == a || outline[other] == b || outline[other] == c) continue;
        if (PointInTriangle(outline[other], a, b, c)) {
          contains = true;
          break;
        }
      }
      if (contains) continue;
      triangles.push_back({ia, ib, ic});
      remaining.erase(remaining.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) {
      // Only collinear runs are left (or the outline self-intersects): drop the flattest corner
      // so the loop terminates; the result stays watertight along the outline.
      remaining.erase(remaining.begin());
    }
  }
  if (remaining.size() == 3) triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

Geometry Extrusion(const std::vector<Vector2d>& outline_in, double z0, double z1, UvMapping uv) {
  std::vector<Vector2d> outline = outline_in;
  if (SignedArea(outline) < 0.0) std::reverse(outline.begin(), outline.end());
  const auto caps = TriangulatePolygon(outline);
  const Eigen::AlignedBox2d bounds = [&] {
    Eigen::AlignedBox2d b;
    for (const auto& p : outline) b.extend(p);
    return b;
  }();
  auto cap_uv = [&](const Vector2d& p) -> Vector2d {
    if (uv.tile_m > 0.0) return p / uv.tile_m;
    return (p - bounds.min()).cwiseQuotient(bounds.sizes().cwiseMax(1e-9));
  };
  Geometry g;
  for (const auto& t : caps) {
    const Vector2d &a = outline[t[0]], &b = outline[t[1]], &c = outline[t[2]];
    AddFlatTriangle(g, Vector3d(a.x(), a.y(), z1), Vector3d(b.x(), b.y(), z1),
                    Vector3d(c.x(), c.y(), z1), cap_uv(a), cap_uv(b), cap_uv(c));
    AddFlatTriangle(g, Vector3d(a.x(), a.y(), z0), Vector3d(c.x(), c.y(), z0),
                    Vector3d(b.x(), b.y(), z0), cap_uv(a), cap_uv(c), cap_uv(b));
  }
  double perimeter = 0.0;
  const double height_scale = uv.tile_m > 0.0 ? uv.tile_m : (z1 - z0);
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vector2d& a = outline[i];
    const Vector2d& b = outline[(i + 1) % outline.size()];
    const double len = (b - a).norm();
    const double u0 = uv.tile_m > 0.0 ? perimeter / uv.tile_m : 0.0;
    const double u1 = uv.tile_m > 0.0 ? (perimeter + len) / uv.tile_m : 1.0;
    const double v0 = uv.tile_m > 0.0 ? z0 / height_scale : 0.0;
    const double v1 = uv.tile_m > 0.0 ? z1 / height_scale : 1.0;
    AddFlatQuad(g, Vector3d(a.x(), a.y(), z0), Vector3d(b.x(), b.y(), z0),
                Vector3d(b.x(), b.y(), z1), Vector3d(a.x(), a.y(), z1), Vector2d(u0, v0),
                Vector2d(u1, v0), Vector2d(u1, v1), Vector2d(u0, v1));
    perimeter += len;
  }
  return OrientedOutward(std::move(g));
}

Geometry Loft(const std::vector<std::vector<Vector3d>>& rings) {
  Geometry g;
  const int n = static_cast<int>(rings.size());
  const int m = static_cast<int>(rings.front().size());
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const int jn = (j + 1) % m;
      const double u0 = static_cast<double>(j) / m, u1 = static_cast<double>(j + 1) / m;
      const double v0 = static_cast<double>(i) / (n - 1), v1 = static_cast<double>(i + 1) / (n - 1);
      AddFlatQuad(g, rings[i][j], rings[i][jn], rings[i + 1][jn], rings[i + 1][j], Vector2d(u0, v0),
                  Vector2d(u1, v0), Vector2d(u1, v1), Vector2d(u0, v1));
    }
  }
  const Vector2d zero = Vector2d::Zero();
  for (int j = 1; j + 1 < m; ++j) {
    AddFlatTriangle(g, rings[0][0], rings[0][j + 1], rings[0][j], zero, zero, zero);
    AddFlatTriangle(g, rings[n - 1][0], rings[n - 1][j], rings[n - 1][j + 1], zero, zero, zero);
  }
  return OrientedOutward(std::move(g));
}

Geometry Quad(const Vector3d& p0, const Vector3d& p1, const Vector3d& p2, const Vector3d& p3,
              const std::array<Vector2d, 4>& uvs) {
  Geometry g;
  AddFlatQuad(g, p0, p1, p2, p3, uvs[0], uvs[1], uvs[2], uvs[3]);
  return g;
}

Geometry Disc(double radius, int segments) {
  Geometry g;
  const Vector3d centre = Vector3d::Zero();
  for (int j = 0; j < segments; ++j) {
    const double t0 = 2.0 * std::numbers::pi * j / segments;
    const double t1 = 2.0 * std::numbers::pi * (j + 1) / segments;
    const Vector3d a(0, radius * std::cos(t0), radius * std::sin(t0));
    const Vector3d b(0, radius * std::cos(t1), radius * std::sin(t1));
    auto uv = [&](const Vector3d& p) {
      return Vector2d(0.5 + p.y() / (2 * radius), 0.5 + p.z() / (2 * radius));
    };
    AddFlatTriangle(g, centre, a, b, uv(centre), uv(a), uv(b));
  }
  return g;
}

}  // namespace semloc::scenes::generator
