#include "harness/internal/multimodal_outputs.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/text_file.h"

namespace semloc::harness::internal {
namespace fs = std::filesystem;
namespace {

std::string Fixed(double value, int digits = 4) {
  if (!std::isfinite(value)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string MaxF1Csv(const MultimodalEvalSummary& summary) {
  std::ostringstream csv;
  csv << "features,class,max_f1,delta\n";
  for (const MaxF1Row& r : summary.rows) {
    csv << r.features << "," << r.class_name << "," << Fixed(r.max_f1) << "," << Fixed(r.delta)
        << "\n";
  }
  return csv.str();
}

std::string FoldsCsv(const MultimodalEvalSummary& summary) {
  std::ostringstream csv;
  csv << "features,class,fold,max_f1\n";
  for (const MaxF1Row& r : summary.rows) {
    for (size_t f = 0; f < r.fold_max_f1.size(); ++f) {
      csv << r.features << "," << r.class_name << "," << f << "," << Fixed(r.fold_max_f1[f])
          << "\n";
    }
  }
  return csv.str();
}

// One point per true positive (where recall rises) and the last: the curve's shape without a
// row per detection.
std::string PrCsv(const MultimodalEvalSummary& summary,
                  const std::vector<std::vector<multimodal::PrCurve>>& curves) {
  std::ostringstream csv;
  csv << "features,class,threshold,precision,recall\n";
  const size_t n_classes = summary.classes.size();
  for (size_t i = 0; i < summary.rows.size(); ++i) {
    const multimodal::PrCurve& curve = curves[i / n_classes][i % n_classes];
    double last_recall = -1.0;
    for (size_t p = 0; p < curve.points.size(); ++p) {
      const multimodal::PrPoint& q = curve.points[p];
      if (q.recall == last_recall && p + 1 != curve.points.size()) continue;
      last_recall = q.recall;
      csv << summary.rows[i].features << "," << summary.rows[i].class_name << ","
          << Fixed(q.threshold, 6) << "," << Fixed(q.precision) << "," << Fixed(q.recall) << "\n";
    }
  }
  return csv.str();
}

void Polyline(cv::Mat& image, const std::vector<cv::Point>& points, const cv::Scalar& colour,
              bool dashed) {
  // Dashes by arc length: 6 px drawn, 4 px left out.
  double run = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    const cv::Point a = points[i - 1], b = points[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!dashed) {
      cv::line(image, a, b, colour, 2, cv::LINE_AA);
      continue;
    }
    for (double s = 0.0; s < length; s += 1.0) {
      if (std::fmod(run + s, 10.0) < 6.0) {
        const double t0 = s / length, t1 = std::min(1.0, (s + 1.0) / length);
        cv::line(image, a + (b - a) * t0, a + (b - a) * t1, colour, 2, cv::LINE_AA);
      }
    }
    run += length;
  }
}

// Fig. 8: a panel per class, precision against recall.
void WritePrPicture(const fs::path& path, const MultimodalEvalSummary& summary,
                    const std::vector<std::vector<multimodal::PrCurve>>& curves) {
  const int panel = 300, margin = 40, columns = 3;
  const int n = static_cast<int>(summary.classes.size());
  const int rows = (n + columns - 1) / columns;
  // A band of 24 px at the bottom holds the legend.
  cv::Mat image(rows * (panel + 2 * margin) + 24, columns * (panel + 2 * margin), CV_8UC3,
                cv::Scalar(255, 255, 255));
  const int multimodal_set = static_cast<int>(curves.size()) - 1;
  for (int c = 0; c < n; ++c) {
    const cv::Point origin((c % columns) * (panel + 2 * margin) + margin,
                           (c / columns) * (panel + 2 * margin) + margin + panel);
    const auto at = [&](double recall, double precision) {
      return origin + cv::Point(static_cast<int>(std::lround(recall * panel)),
                                -static_cast<int>(std::lround(precision * panel)));
    };
    cv::rectangle(image, at(0, 1), at(1, 0), cv::Scalar(0, 0, 0), 1);
    for (int t = 1; t < 5; ++t) {
      cv::line(image, at(0.25 * t, 0), at(0.25 * t, 1), cv::Scalar(225, 225, 225), 1);
      cv::line(image, at(0, 0.25 * t), at(1, 0.25 * t), cv::Scalar(225, 225, 225), 1);
    }
    for (int set : {0, multimodal_set}) {
      std::vector<cv::Point> points;
      for (const multimodal::PrPoint& p : curves[set][c].points) {
        points.push_back(at(p.recall, p.precision));
      }
      // BGR: image-only blue dashed, multi-modal red solid.
      Polyline(image, points, set == 0 ? cv::Scalar(200, 60, 0) : cv::Scalar(0, 0, 210), set == 0);
    }
    const std::string title = summary.classes[c].class_name + "  F1 " +
                              Fixed(curves[0][c].max_f1, 2) + " / " +
                              Fixed(curves[multimodal_set][c].max_f1, 2);
    cv::putText(image, title, at(0, 1) + cv::Point(0, -10), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    const cv::Scalar black(0, 0, 0);
    cv::putText(image, "recall", at(0.42, 0) + cv::Point(0, 30), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                black, 1, cv::LINE_AA);
    cv::putText(image, "precision", at(0, 1) + cv::Point(-36, 14), cv::FONT_HERSHEY_SIMPLEX, 0.3,
                black, 1, cv::LINE_AA);
    for (int t = 0; t <= 2; ++t) {
      const std::string label = t == 0 ? "0" : t == 1 ? "0.5" : "1";
      cv::putText(image, label, at(0.5 * t, 0) + cv::Point(-6, 14), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                  black, 1, cv::LINE_AA);
      if (t > 0) {
        cv::putText(image, label, at(0, 0.5 * t) + cv::Point(-24, 4), cv::FONT_HERSHEY_SIMPLEX,
                    0.35, black, 1, cv::LINE_AA);
      }
    }
  }
  const cv::Point legend(margin, image.rows - 12);
  Polyline(image, {legend, legend + cv::Point(30, 0)}, cv::Scalar(200, 60, 0), true);
  cv::putText(image, "image only", legend + cv::Point(36, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  Polyline(image, {legend + cv::Point(130, 0), legend + cv::Point(160, 0)}, cv::Scalar(0, 0, 210),
           false);
  cv::putText(image, "multi-modal", legend + cv::Point(166, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error("cannot write " + path.string());
}

nlohmann::ordered_json Number(double value, double scale = 1e4) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value * scale) / scale;
}

std::string SummaryJson(const MultimodalEvalSummary& s) {
  nlohmann::ordered_json j;
  j["scene"] = s.scene_name;
  j["views"] = s.views;
  j["scenes"] = s.scenes;
  j["detector_views"] = s.detector_views;
  j["folds"] = s.folds;
  j["search"] = s.search;
  if (s.search != "exact") j["cascade_slack"] = Number(s.cascade_slack);
  j["fallback_models"] = s.fallback_models;
  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (const MultimodalClassSummary& c : s.classes) {
    classes.push_back({{"class", c.class_name},
                       {"positives", c.positives},
                       {"negatives", c.negatives},
                       {"aspect", Number(c.aspect)},
                       {"dictionary_patches", c.dictionary_patches},
                       {"labelled", c.labelled},
                       {"candidates", c.candidates}});
  }
  j["classes"] = std::move(classes);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const MaxF1Row& r : s.rows) {
    rows.push_back({{"features", r.features},
                    {"class", r.class_name},
                    {"max_f1", Number(r.max_f1)},
                    {"delta", Number(r.delta)},
                    {"fold_min", Number(r.fold_min)},
                    {"fold_max", Number(r.fold_max)}});
  }
  j["max_f1"] = std::move(rows);
  // Wall-clock times: the only values that differ between runs of the same seed.
  nlohmann::ordered_json timing;
  timing["super_resolution_ms_per_view"] = Number(s.super_resolution_ms, 10);
  timing["detect_ms_per_view"] = Number(s.detect_ms, 10);
  timing["features_ms_per_view"] = Number(s.features_ms, 10);
  nlohmann::ordered_json per_class = nlohmann::ordered_json::object();
  for (const MultimodalClassSummary& c : s.classes) {
    per_class[c.class_name] = {{"train_s", Number(c.train_s, 10)},
                               {"detect_ms_per_view", Number(c.detect_ms, 10)}};
  }
  timing["classes"] = std::move(per_class);
  timing["total_s"] = Number(s.total_s, 10);
  j["timing"] = std::move(timing);
  return j.dump(1) + "\n";
}

}  // namespace

void PrepareMultimodalOutputs(const fs::path& out, const std::string& marker) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error || !fs::is_directory(out)) {
    throw std::runtime_error("cannot create output folder " + out.string() + ": " +
                             (error ? error.message() : "it exists and is not a folder"));
  }
  fs::remove(out / marker, error);
}

void WriteMultimodalOutputs(const fs::path& out, const MultimodalEvalSummary& summary,
                            const std::vector<std::vector<multimodal::PrCurve>>& curves) {
  WriteTextFile(out / "max_f1.csv", MaxF1Csv(summary));
  WriteTextFile(out / "max_f1_folds.csv", FoldsCsv(summary));
  WriteTextFile(out / "max_f1.md", MaxF1Markdown(summary));
  WriteTextFile(out / "pr.csv", PrCsv(summary, curves));
  WritePrPicture(out / "pr_curves.png", summary, curves);
  WriteTextFile(out / "summary.json", SummaryJson(summary));
}

}  // namespace semloc::harness::internal

namespace semloc::harness {

std::string MaxF1Markdown(const MultimodalEvalSummary& summary) {
  std::ostringstream md;
  md << "| features |";
  for (const MultimodalClassSummary& c : summary.classes) md << " " << c.class_name << " |";
  md << "\n|---|";
  for (size_t c = 0; c < summary.classes.size(); ++c) md << "---|";
  md << "\n";
  const size_t n = summary.classes.size();
  for (size_t i = 0; i < summary.rows.size(); i += n) {
    md << "| " << summary.rows[i].features << " |";
    for (size_t c = 0; c < n; ++c) {
      const MaxF1Row& r = summary.rows[i + c];
      md << " " << internal::Fixed(r.max_f1, 3);
      if (i > 0) md << " (" << (r.delta >= 0 ? "+" : "") << internal::Fixed(r.delta, 3) << ")";
      md << " |";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace semloc::harness
