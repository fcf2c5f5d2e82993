#include "core/coco.h"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/annotations.h"
#include "core/error.h"

namespace semloc {
namespace {

// Columns [first, last] of one object, in image columns (first <= last).
struct Columns {
  int first = 0, last = 0;
};

// The column intervals an instance's occupied columns give: [min, max] in an image; in a
// panorama CircularColumnSpan (the span the per-frame annotations' boxes use), split in two
// where it wraps across the seam.
std::vector<Columns> SpansOf(const std::vector<bool>& occupied, bool wraps) {
  const int width = static_cast<int>(occupied.size());
  if (wraps) {
    const auto span = CircularColumnSpan(occupied);
    if (!span) return {};
    if (span->first <= span->second) return {{span->first, span->second}};
    return {{span->first, width - 1}, {0, span->second}};
  }
  int min = width, max = -1;
  for (int u = 0; u < width; ++u) {
    if (occupied[u]) {
      min = std::min(min, u);
      max = std::max(max, u);
    }
  }
  if (max < 0) return {};
  return {{min, max}};
}

// The mask of the pixels of `id` within `columns` as COCO's uncompressed RLE (column-major),
// with its area and bounding box, in one pass.
void MaskOf(const ImageU16& ids, int id, const Columns& columns, CocoObject& o) {
  bool current = false;
  long run = 0;
  int x0 = ids.width, x1 = -1, y0 = ids.height, y1 = -1;
  for (int u = 0; u < ids.width; ++u) {
    for (int v = 0; v < ids.height; ++v) {
      const bool in = u >= columns.first && u <= columns.last && ids.at(u, v) == id;
      if (in != current) {
        o.rle_counts.push_back(run);
        run = 0;
        current = in;
      }
      ++run;
      if (!in) continue;
      ++o.area;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  o.rle_counts.push_back(run);
  o.x = x0;
  o.y = y0;
  o.width = x1 - x0 + 1;
  o.height = y1 - y0 + 1;
}

}  // namespace

std::vector<CocoObject> CocoObjectsOf(const ImageU16& instance_id, const ImageU16& class_id,
                                      bool wraps) {
  if (instance_id.width != class_id.width || instance_id.height != class_id.height ||
      instance_id.channels != 1 || class_id.channels != 1) {
    throw InputError(
        "CocoObjectsOf: instance ids " + std::to_string(instance_id.width) + "x" +
        std::to_string(instance_id.height) + "x" + std::to_string(instance_id.channels) +
        " and class ids " + std::to_string(class_id.width) + "x" + std::to_string(class_id.height) +
        "x" + std::to_string(class_id.channels) + ": expected two one-channel images of one size");
  }
  // Per instance: its class (first pixel) and occupied columns; rows bounded per span below.
  struct Seen {
    int class_id = 0;
    std::vector<bool> columns;
  };
  std::map<int, Seen> seen;
  for (int v = 0; v < instance_id.height; ++v) {
    for (int u = 0; u < instance_id.width; ++u) {
      const int id = instance_id.at(u, v);
      if (id == 0) continue;
      auto [it, added] = seen.try_emplace(id);
      if (added) {
        it->second.class_id = class_id.at(u, v);
        it->second.columns.assign(instance_id.width, false);
      }
      it->second.columns[u] = true;
    }
  }
  std::vector<CocoObject> objects;
  for (const auto& [id, s] : seen) {
    if (s.class_id <= 0) continue;
    const std::vector<Columns> spans = SpansOf(s.columns, wraps);
    for (const Columns& span : spans) {
      CocoObject o;
      o.instance_id = id;
      o.class_id = s.class_id;
      o.seam_part = spans.size() == 2;
      MaskOf(instance_id, id, span, o);
      if (o.area == 0) continue;
      objects.push_back(std::move(o));
    }
  }
  return objects;
}

CocoWriter::CocoWriter(std::string description, std::vector<std::string> class_names)
    : description_(std::move(description)), class_names_(std::move(class_names)) {}

void CocoWriter::AddImage(const std::string& file_name, const std::string& sensor, int frame,
                          const ImageU16& instance_id, const ImageU16& class_id, bool wraps) {
  Image image{file_name,
              sensor,
              frame,
              instance_id.width,
              instance_id.height,
              CocoObjectsOf(instance_id, class_id, wraps)};
  num_objects_ += static_cast<int>(image.objects.size());
  images_.push_back(std::move(image));
}

void CocoWriter::Write(const std::filesystem::path& path) const {
  nlohmann::ordered_json j;
  j["info"] = {{"description", description_}, {"masks", "uncompressed RLE, column-major"}};
  j["licenses"] = nlohmann::json::array();
  nlohmann::ordered_json categories = nlohmann::json::array();
  for (size_t k = 0; k < class_names_.size(); ++k) {
    categories.push_back({{"id", k + 1}, {"name", class_names_[k]}, {"supercategory", "landmark"}});
  }
  nlohmann::ordered_json images = nlohmann::json::array();
  nlohmann::ordered_json annotations = nlohmann::json::array();
  int annotation_id = 0;
  for (size_t i = 0; i < images_.size(); ++i) {
    const Image& image = images_[i];
    const int image_id = static_cast<int>(i) + 1;
    images.push_back({{"id", image_id},
                      {"file_name", image.file_name},
                      {"width", image.width},
                      {"height", image.height},
                      {"frame", image.frame},
                      {"sensor", image.sensor}});
    for (const CocoObject& o : image.objects) {
      annotations.push_back(
          {{"id", ++annotation_id},
           {"image_id", image_id},
           {"category_id", o.class_id},
           {"bbox", {o.x, o.y, o.width, o.height}},
           {"area", o.area},
           {"iscrowd", 0},
           {"segmentation", {{"size", {image.height, image.width}}, {"counts", o.rle_counts}}},
           {"instance_id", o.instance_id},
           {"seam_part", o.seam_part}});
    }
  }
  j["images"] = std::move(images);
  j["annotations"] = std::move(annotations);
  j["categories"] = std::move(categories);
  errno = 0;
  std::ofstream out(path);
  out << j.dump() << '\n';
  out.close();
  if (!out) throw std::runtime_error(CannotWrite(path.string(), errno));
}

}  // namespace semloc
