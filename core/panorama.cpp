#include "core/panorama.h"

#include <sstream>

#include "core/internal/image_checks.h"

namespace semloc {
std::string Panorama::Validate() const {
  std::ostringstream out;
  out << camera.Validate();
  internal::CheckImageShape(rgb, "Panorama", "rgb", camera.width, camera.height, 3, out);
  internal::CheckImageShape(range, "Panorama", "range", camera.width, camera.height, 1, out);
  internal::CheckImageShape(class_id, "Panorama", "class_id", camera.width, camera.height, 1, out);
  internal::CheckImageShape(instance_id, "Panorama", "instance_id", camera.width, camera.height, 1,
                            out);
  return out.str();
}

}  // namespace semloc
