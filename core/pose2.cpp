#include "core/pose2.h"

#include <cmath>
#include <cstdio>

#include "core/angles.h"

namespace semloc {

Pose2 Pose2::operator*(const Pose2& other) const {
  const Eigen::Vector2d t = TransformPoint({other.x, other.y});
  return {t.x(), t.y(), WrapAngle(yaw + other.yaw)};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {-c * x - s * y, s * x - c * y, WrapAngle(-yaw)};
}

Eigen::Vector2d Pose2::TransformPoint(const Eigen::Vector2d& point) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * point.x() - s * point.y(), y + s * point.x() + c * point.y()};
}

Eigen::Vector2d Pose2::InverseTransformPoint(const Eigen::Vector2d& point) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = point.x() - x, dy = point.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

double Pose2::BearingTo(const Eigen::Vector2d& point_parent) const {
  return WrapAngle(std::atan2(point_parent.y() - y, point_parent.x() - x) - yaw);
}

bool Pose2::IsFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }

std::string Pose2::ToString() const {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%.3f, %.3f, %.2f deg)", x, y, RadToDeg(yaw));
  return buffer;
}

}  // namespace semloc
