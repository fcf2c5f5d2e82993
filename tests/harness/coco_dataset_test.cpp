// `semloc dataset --coco` on the office (panoramas and camera frames), checked by a reader
// written from COCO's format description (cocodataset.org, "Data format": images, annotations
// with bbox [x, y, width, height], area, iscrowd and RLE segmentation {size: [h, w], counts}
// in column-major order from a run of zeros; categories) rather than from core/coco.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "harness/dataset_job.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A folder per process: ctest runs the tests of this file side by side, each writing the
// dataset once; removed at exit.
struct ProcessFolder {
  fs::path path = fs::temp_directory_path() / ("semloc_coco_dataset-" + std::to_string(getpid()));
  ~ProcessFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};
const ProcessFolder kFolder;
const fs::path& kOut = kFolder.path;

const DatasetJobSummary& Written() {
  static const DatasetJobSummary summary = [] {
    const scenes::SceneDescription scene =
        scenes::LoadScene(fs::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
    DatasetJobOptions options;
    options.num_frames = 2;
    options.width = 512;
    options.height = 128;
    options.force = true;
    options.coco = true;
    return RunDatasetJob(scene, kOut, options);
  }();
  return summary;
}

json Coco() {
  Written();
  std::ifstream in(kOut / "annotations" / "coco.json");
  return json::parse(in);
}

TEST(CocoDataset, HasTheFormatsSectionsWithUniqueIds) {
  const json coco = Coco();
  for (const char* key : {"info", "images", "annotations", "categories"}) {
    EXPECT_TRUE(coco.contains(key)) << key;
  }
  // Two frames, each a panorama and a camera image.
  ASSERT_EQ(coco["images"].size(), 4u);
  EXPECT_EQ(Written().coco_images, 4);
  std::set<int> image_ids, annotation_ids, category_ids;
  for (const json& c : coco["categories"]) {
    EXPECT_TRUE(category_ids.insert(c["id"].get<int>()).second);
    EXPECT_FALSE(c["name"].get<std::string>().empty());
  }
  for (const json& i : coco["images"]) EXPECT_TRUE(image_ids.insert(i["id"].get<int>()).second);
  for (const json& a : coco["annotations"]) {
    EXPECT_TRUE(annotation_ids.insert(a["id"].get<int>()).second);
    EXPECT_TRUE(image_ids.count(a["image_id"].get<int>())) << a["id"];
    EXPECT_TRUE(category_ids.count(a["category_id"].get<int>())) << a["id"];
    EXPECT_EQ(a["iscrowd"].get<int>(), 0);
  }
  EXPECT_EQ(static_cast<int>(annotation_ids.size()), Written().coco_objects);
  EXPECT_GT(annotation_ids.size(), 10u);
}

// Every annotation's mask decodes to exactly its instance's pixels inside its box (read from the
// dataset's instance image), its area counts them and its box is their bounding box; every
// instance with a class in an image has at least one annotation.
TEST(CocoDataset, MasksBoxesAndAreasMatchTheInstanceImages) {
  const json coco = Coco();
  std::map<int, std::vector<const json*>> by_image;
  for (const json& a : coco["annotations"]) by_image[a["image_id"].get<int>()].push_back(&a);
  for (const json& image : coco["images"]) {
    std::string file = image["file_name"].get<std::string>();
    ASSERT_TRUE(fs::exists(kOut / file)) << file;
    const std::string instance_file = file.replace(file.find("rgb/"), 4, "instance/");
    const ImageU16 instances = ReadU16Png(kOut / instance_file);
    const ImageU16 classes = ReadU16Png(
        kOut / std::string(instance_file).replace(instance_file.find("instance/"), 9, "class/"));
    const int w = image["width"].get<int>(), h = image["height"].get<int>();
    ASSERT_EQ(instances.width, w);
    ASSERT_EQ(instances.height, h);
    std::set<int> annotated;
    for (const json* a : by_image[image["id"].get<int>()]) {
      const json& segmentation = (*a)["segmentation"];
      ASSERT_EQ(segmentation["size"], json::array({h, w}));
      std::vector<int> mask(static_cast<size_t>(w) * h, 0);
      long index = 0, total = 0;
      int value = 0;
      for (const json& count : segmentation["counts"]) {
        const long run = count.get<long>();
        ASSERT_GE(run, 0);
        for (long k = 0; k < run; ++k, ++index) {
          ASSERT_LT(index, static_cast<long>(w) * h);
          mask[(index % h) * w + index / h] = value;  // column-major.
        }
        total += run;
        value = 1 - value;
      }
      EXPECT_EQ(total, static_cast<long>(w) * h);
      const int id = (*a)["instance_id"].get<int>();
      annotated.insert(id);
      const std::vector<int> box = (*a)["bbox"].get<std::vector<int>>();
      ASSERT_EQ(box.size(), 4u);
      EXPECT_GE(box[0], 0);
      EXPECT_GE(box[1], 0);
      EXPECT_LE(box[0] + box[2], w);
      EXPECT_LE(box[1] + box[3], h);
      long area = 0;
      int x0 = w, x1 = -1, y0 = h, y1 = -1;
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          const bool in_box =
              u >= box[0] && u < box[0] + box[2] && v >= box[1] && v < box[1] + box[3];
          if (in_box && instances.at(u, v) == id) {
            ASSERT_EQ(mask[v * w + u], 1);
          }
          if (!mask[v * w + u]) continue;
          ASSERT_EQ(instances.at(u, v), id) << "mask pixel off the instance at " << u << "," << v;
          ++area;
          x0 = std::min(x0, u);
          x1 = std::max(x1, u);
          y0 = std::min(y0, v);
          y1 = std::max(y1, v);
        }
      }
      EXPECT_EQ((*a)["area"].get<long>(), area);
      EXPECT_EQ(box, std::vector<int>({x0, y0, x1 - x0 + 1, y1 - y0 + 1}));
    }
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (instances.at(u, v) != 0 && classes.at(u, v) != 0) {
          EXPECT_TRUE(annotated.count(instances.at(u, v)))
              << file << " instance " << instances.at(u, v);
        }
      }
    }
  }
}

TEST(CocoDataset, IsRefusedWithShards) {
  DatasetJobOptions options;
  options.coco = true;
  options.shard_count = 2;
  EXPECT_NE(options.Validate().find("the COCO file covers the whole dataset"), std::string::npos);
}

}  // namespace
}  // namespace semloc::harness
