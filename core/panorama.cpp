#include "core/panorama.h"

#include <sstream>

namespace semloc {
namespace {

template <typename T>
void CheckChannel(const Image<T>& image, const char* name, const PanoramaCamera& camera,
                  int channels, std::ostringstream& out) {
  if (image.width != camera.width || image.height != camera.height || image.channels != channels ||
      image.data.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    out << "Panorama." << name << " is " << image.width << "x" << image.height << "x"
        << image.channels << ": expected " << camera.width << "x" << camera.height << "x"
        << channels << "\n";
  }
}

}  // namespace

std::string Panorama::Validate() const {
  std::ostringstream out;
  out << camera.Validate();
  CheckChannel(rgb, "rgb", camera, 3, out);
  CheckChannel(range, "range", camera, 1, out);
  CheckChannel(class_id, "class_id", camera, 1, out);
  CheckChannel(instance_id, "instance_id", camera, 1, out);
  return out.str();
}

}  // namespace semloc
