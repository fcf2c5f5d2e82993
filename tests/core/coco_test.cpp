// COCO objects of id images (core/coco.h): boxes, areas, masks and the split at a panorama's
// seam, on small hand-built images.
#include "core/coco.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"

namespace semloc {
namespace {

// Decodes COCO's uncompressed RLE (column-major, from a run of zeros) into a row-major mask.
std::vector<int> Decode(const std::vector<long>& counts, int width, int height) {
  std::vector<int> mask(static_cast<size_t>(width) * height, 0);
  long i = 0;
  int value = 0;
  for (const long run : counts) {
    for (long k = 0; k < run; ++k, ++i) mask[(i % height) * width + i / height] = value;
    value = 1 - value;
  }
  return mask;
}

// A 16 x 4 image: instance 7 (class 2) on columns 14, 15, 0 and 1 of rows 1-2; instance 9
// (class 1) on columns 5 and 9 of row 3 (two pieces); instance 4 with class 0.
struct Images {
  ImageU16 instances{16, 4, 1, 0};
  ImageU16 classes{16, 4, 1, 0};
  Images() {
    for (int v = 1; v <= 2; ++v) {
      for (int u : {14, 15, 0, 1}) {
        instances.at(u, v) = 7;
        classes.at(u, v) = 2;
      }
    }
    for (int u : {5, 9}) {
      instances.at(u, 3) = 9;
      classes.at(u, 3) = 1;
    }
    instances.at(11, 0) = 4;
  }
};

TEST(CocoObjects, AnInstanceAcrossThePanoramasSeamIsSplitInTwo) {
  const Images im;
  const std::vector<CocoObject> objects = CocoObjectsOf(im.instances, im.classes, true);
  ASSERT_EQ(objects.size(), 3u);  // 7 twice, 9 once; 4 has no class.
  const CocoObject& right = objects[0];
  const CocoObject& left = objects[1];
  EXPECT_EQ(right.instance_id, 7);
  EXPECT_TRUE(right.seam_part);
  EXPECT_EQ(right.class_id, 2);
  EXPECT_EQ(std::vector<int>({right.x, right.y, right.width, right.height}),
            std::vector<int>({14, 1, 2, 2}));
  EXPECT_EQ(std::vector<int>({left.x, left.y, left.width, left.height}),
            std::vector<int>({0, 1, 2, 2}));
  EXPECT_EQ(right.area, 4);
  EXPECT_EQ(left.area, 4);
  EXPECT_EQ(objects[2].instance_id, 9);
  EXPECT_FALSE(objects[2].seam_part);
}

TEST(CocoObjects, InAPerspectiveImageTheSameInstanceIsOneWideBox) {
  const Images im;
  const std::vector<CocoObject> objects = CocoObjectsOf(im.instances, im.classes, false);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(std::vector<int>({objects[0].x, objects[0].width}), std::vector<int>({0, 16}));
  EXPECT_EQ(objects[0].area, 8);
  EXPECT_FALSE(objects[0].seam_part);
}

TEST(CocoObjects, PiecesOfOneInstanceShareOneBoxAwayFromTheSeam) {
  const Images im;
  const std::vector<CocoObject> objects = CocoObjectsOf(im.instances, im.classes, true);
  const CocoObject& o = objects[2];
  EXPECT_EQ(std::vector<int>({o.x, o.y, o.width, o.height}), std::vector<int>({5, 3, 5, 1}));
  EXPECT_EQ(o.area, 2);
}

TEST(CocoObjects, MasksDecodeToExactlyTheInstancesPixels) {
  const Images im;
  for (const CocoObject& o : CocoObjectsOf(im.instances, im.classes, true)) {
    long sum = 0;
    for (long c : o.rle_counts) sum += c;
    EXPECT_EQ(sum, 16 * 4);
    const std::vector<int> mask = Decode(o.rle_counts, 16, 4);
    long area = 0;
    for (int v = 0; v < 4; ++v) {
      for (int u = 0; u < 16; ++u) {
        const bool in_box = u >= o.x && u < o.x + o.width && v >= o.y && v < o.y + o.height;
        const bool expected = in_box && im.instances.at(u, v) == o.instance_id;
        EXPECT_EQ(mask[v * 16 + u], expected ? 1 : 0)
            << "instance " << o.instance_id << " at (" << u << ", " << v << ")";
        area += mask[v * 16 + u];
      }
    }
    EXPECT_EQ(area, o.area);
  }
}

TEST(CocoObjects, ImagesOfDifferentSizesAreRefused) {
  try {
    CocoObjectsOf(ImageU16(16, 4, 1, 0), ImageU16(8, 4, 1, 0), true);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("expected two one-channel images of one size"));
  }
}

}  // namespace
}  // namespace semloc
