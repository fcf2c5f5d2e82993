#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"

// COCO object-detection annotations of a dataset's images (`semloc dataset --coco`): the format
// of Lin et al., "Microsoft COCO: Common Objects in Context" (2014), as cocodataset.org
// describes it, with masks as uncompressed run-length encodings. Conventions: docs/formats.md.
namespace semloc {

// One object of one image: the pixels of one instance id (or, in a panorama, one side of the
// seam of it). Boxes are [x, y, width, height] in pixels from the image's top-left corner,
// around whole pixels; the mask is COCO's uncompressed RLE of the height x width image read
// column by column, runs alternating from a run of zeros.
struct CocoObject {
  int instance_id = 0;
  int class_id = 0;  // 1-based, the scene's classes.
  int x = 0, y = 0, width = 0, height = 0;
  long area = 0;  // pixels in the mask.
  std::vector<long> rle_counts;
  bool seam_part = false;  // one of the two sides of an instance split at the seam.
};

// The objects of one image from its id images (same size, one channel): one per instance id
// > 0 with a class > 0 (the class of its first pixel in row-major order), in increasing
// instance id. In a panorama (`wraps`), an instance's columns are taken around the cylinder:
// its span is the shortest interval of columns holding all its pixels, and a span across the
// seam gives two objects, the part from the span's start to the last column and the part from
// the first column to its end (both `seam_part`). Throws InputError when the images differ in
// size or channels.
std::vector<CocoObject> CocoObjectsOf(const ImageU16& instance_id, const ImageU16& class_id,
                                      bool wraps);

// Collects a dataset's images and objects and writes them as one COCO JSON file.
class CocoWriter {
 public:
  // Categories are the scene's classes: category id k is class_names[k - 1].
  CocoWriter(std::string description, std::vector<std::string> class_names);

  // Adds an image (`file_name` relative to the dataset folder, e.g. "rgb/000000.png") of
  // trajectory frame `frame` from `sensor` ("panorama" or "camera") with its objects.
  void AddImage(const std::string& file_name, const std::string& sensor, int frame,
                const ImageU16& instance_id, const ImageU16& class_id, bool wraps);

  // Writes the file (creating or replacing it). Throws std::runtime_error when it cannot.
  void Write(const std::filesystem::path& path) const;

  int num_images() const { return static_cast<int>(images_.size()); }
  int num_objects() const { return num_objects_; }

 private:
  struct Image {
    std::string file_name, sensor;
    int frame = 0, width = 0, height = 0;
    std::vector<CocoObject> objects;
  };
  std::string description_;
  std::vector<std::string> class_names_;
  std::vector<Image> images_;
  int num_objects_ = 0;
};

}  // namespace semloc
