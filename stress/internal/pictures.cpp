#include "stress/internal/pictures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace semloc::stress::internal {
namespace {

const cv::Scalar kClassColours[] = {{200, 60, 40},  {40, 140, 220}, {60, 170, 60},
                                    {170, 60, 170}, {20, 180, 200}, {120, 120, 40}};
const cv::Scalar kLineColours[] = {{200, 80, 20}, {20, 20, 210}, {40, 150, 40}, {150, 40, 150}};

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error("cannot write " + path.string());
}

// Number after "param=" in a params label, if the label has it.
std::optional<double> ValueOf(const std::string& label, const std::string& param) {
  std::istringstream in(label);
  std::string word;
  while (in >> word) {
    if (word.rfind(param + "=", 0) != 0) continue;
    try {
      return std::stod(word.substr(param.size() + 1));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

void WriteAliasMap(const std::filesystem::path& path, const localization::FloorPlan& plan,
                   const ObjectMap& map, const std::vector<Pose2>& truth,
                   const PathAmbiguitySummary& oracle) {
  const Eigen::Vector2d size = plan.floor_max() - plan.floor_min();
  const double scale = std::clamp(1200.0 / std::max(size.x(), size.y()), 4.0, 40.0);
  const int width = static_cast<int>(std::ceil(size.x() * scale));
  const int height = static_cast<int>(std::ceil(size.y() * scale));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(90, 90, 90));
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>((x - plan.floor_min().x()) * scale),
                     static_cast<int>(height - 1 - (y - plan.floor_min().y()) * scale));
  };
  for (int r = 0; r < plan.rows(); ++r) {
    for (int c = 0; c < plan.cols(); ++c) {
      const Eigen::Vector2d centre =
          plan.floor_min() + plan.resolution_m() * Eigen::Vector2d(c + 0.5, r + 0.5);
      if (!plan.IsFree(centre)) continue;
      const cv::Point a =
          px(centre.x() - 0.5 * plan.resolution_m(), centre.y() + 0.5 * plan.resolution_m());
      const cv::Point b =
          px(centre.x() + 0.5 * plan.resolution_m(), centre.y() - 0.5 * plan.resolution_m());
      cv::rectangle(image, a, b, cv::Scalar(245, 245, 245), cv::FILLED);
    }
  }
  for (const Landmark& l : map.landmarks) {
    cv::circle(image, px(l.xyz_world.x(), l.xyz_world.y()), 5, kClassColours[(l.class_id - 1) % 6],
               cv::FILLED);
  }
  for (size_t k = 1; k < truth.size(); ++k) {
    cv::line(image, px(truth[k - 1].x, truth[k - 1].y), px(truth[k].x, truth[k].y),
             cv::Scalar(0, 160, 0), 2);
  }
  for (const PathAmbiguity& step : oracle.steps) {
    for (const Pose2& a : step.far_aliases) {
      cv::circle(image, px(a.x, a.y), 3, cv::Scalar(0, 140, 255), cv::FILLED);
    }
    for (const Pose2& a : step.history_aliases) {
      cv::circle(image, px(a.x, a.y), 4, cv::Scalar(0, 0, 220), cv::FILLED);
      cv::line(image, px(a.x, a.y), px(a.x + 0.8 * std::cos(a.yaw), a.y + 0.8 * std::sin(a.yaw)),
               cv::Scalar(0, 0, 220), 1);
    }
  }
  cv::putText(
      image, "path (green), far aliases of one frame (orange), not ruled out by the path (red)",
      cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  WritePng(path, image);
}

void WriteSweepPlot(const std::filesystem::path& path, const std::string& title,
                    const std::string& param, const std::vector<const ResultRow*>& rows) {
  // detector -> value -> (successes, runs, covered, ambiguous steps)
  std::map<std::string, std::map<double, std::array<double, 4>>> table;
  for (const ResultRow* r : rows) {
    const std::optional<double> v = ValueOf(r->params, param);
    if (!v) continue;
    std::array<double, 4>& cell = table[r->detector][*v];
    cell[0] += r->succeeded;
    cell[1] += 1;
    if (r->covered_steps) {
      cell[2] += *r->covered_steps;
      cell[3] += r->ambiguous_steps;
    }
  }
  const int width = 640, height = 400;
  const cv::Rect box(60, 40, width - 90, height - 100);
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(image, box, cv::Scalar(0, 0, 0));
  double lo = 1e300, hi = -1e300;
  for (const auto& [d, values] : table) {
    for (const auto& [v, cell] : values) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (hi <= lo) hi = lo + 1.0;
  const auto at = [&](double x, double y) {
    return cv::Point(box.x + static_cast<int>((x - lo) / (hi - lo) * box.width),
                     box.y + box.height - static_cast<int>(y * box.height));
  };
  int line = 0;
  for (const auto& [detector, values] : table) {
    const cv::Scalar colour = kLineColours[line % 4];
    cv::Point last_s, last_c;
    bool first = true, first_c = true;
    for (const auto& [v, cell] : values) {
      const cv::Point s = at(v, cell[0] / cell[1]);
      cv::circle(image, s, 4, colour, cv::FILLED);
      if (!first) cv::line(image, last_s, s, colour, 2);
      last_s = s;
      first = false;
      if (cell[3] > 0) {
        const cv::Point c = at(v, cell[2] / cell[3]);
        cv::circle(image, c, 3, colour, 1);
        if (!first_c) cv::line(image, last_c, c, colour, 1, cv::LINE_AA);
        last_c = c;
        first_c = false;
      }
    }
    cv::putText(image, detector + ": success (solid), mode coverage (thin)",
                cv::Point(box.x + 8, box.y + 18 + 18 * line), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                colour, 1, cv::LINE_AA);
    ++line;
  }
  for (int i = 0; i <= 4; ++i) {
    const double y = i / 4.0;
    cv::putText(image, cv::format("%.2f", y), cv::Point(14, at(lo, y).y + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    const double x = lo + (hi - lo) * i / 4.0;
    cv::putText(image, cv::format("%g", x), cv::Point(at(x, 0).x - 10, box.y + box.height + 18),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(image, title, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
  cv::putText(image, param, cv::Point(box.x + box.width / 2 - 60, height - 20),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  WritePng(path, image);
}

}  // namespace semloc::stress::internal
