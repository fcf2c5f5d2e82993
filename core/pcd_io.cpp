#define PCL_NO_PRECOMPILE
#include "core/pcd_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/internal/pcd_header.h"

namespace semloc::internal {

// The on-disk point: PCL's x y z (+ padding) followed by the LaserPoint fields.
struct EIGEN_ALIGN16 PcdLaserPoint {
  PCL_ADD_POINT4D;
  std::uint32_t label;
  std::uint32_t class_id;
  float range;
  float true_range;
  float ox, oy, oz;
  float dx, dy, dz;
  float time;
  std::uint8_t status;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace semloc::internal

POINT_CLOUD_REGISTER_POINT_STRUCT(
    semloc::internal::PcdLaserPoint,
    (float, x, x)(float, y, y)(float, z, z)(std::uint32_t, label, label)(std::uint32_t, class_id,
                                                                         class_id)(float, range,
                                                                                   range)(
        float, true_range, true_range)(float, ox, ox)(float, oy, oy)(float, oz, oz)(float, dx, dx)(
        float, dy, dy)(float, dz, dz)(float, time, time)(std::uint8_t, status, status))

namespace semloc {
namespace {

using internal::PcdLaserPoint;

const std::vector<std::string> kFields = {"x",     "y",          "z",  "label", "class_id",
                                          "range", "true_range", "ox", "oy",    "oz",
                                          "dx",    "dy",         "dz", "time",  "status"};

Problem FileProblem(const std::filesystem::path& path, const std::string& expected) {
  return Problem{.file = path.string(), .expected = expected};
}

}  // namespace

void WriteLaserScanPcd(const std::filesystem::path& path, const LaserScan& scan) {
  ThrowIfInvalid(scan.Validate(), path.string());
  pcl::PointCloud<PcdLaserPoint> cloud;
  cloud.width = static_cast<std::uint32_t>(scan.width);
  cloud.height = static_cast<std::uint32_t>(scan.height);
  cloud.is_dense = std::all_of(scan.points.begin(), scan.points.end(),
                               [](const LaserPoint& p) { return p.xyz.allFinite(); });
  cloud.points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const LaserPoint& in = scan.points[i];
    PcdLaserPoint& out = cloud.points[i];
    out.x = in.xyz.x();
    out.y = in.xyz.y();
    out.z = in.xyz.z();
    out.data[3] = 1.0f;
    out.label = in.instance_id;
    out.class_id = in.class_id;
    out.range = in.range;
    out.true_range = in.true_range;
    out.ox = in.origin.x();
    out.oy = in.origin.y();
    out.oz = in.origin.z();
    out.dx = in.direction.x();
    out.dy = in.direction.y();
    out.dz = in.direction.z();
    out.time = in.time;
    out.status = static_cast<std::uint8_t>(in.status);
  }
  // PCL reports failures both through the return value and by throwing pcl::IOException.
  int result = -1;
  errno = 0;
  try {
    result = pcl::io::savePCDFileBinary(path.string(), cloud);
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot write " + path.string() + ": " + error.what());
  }
  if (result != 0) throw std::runtime_error(CannotWrite(path.string(), errno));
}

LaserScan ReadLaserScanPcd(const std::filesystem::path& path) {
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  int result = -1;
  internal::PcdHeaderSize header;
  try {
    header = internal::CheckPcdHeader(path);
    // PCL's reader trusts its own parse of the header, which differs from the format in places
    // (it stops early at some malformed lines, reads on past DATA at others) and then crashes on
    // the body. Its header parse alone is safe: it must agree with the check before the body is
    // read.
    pcl::PCLPointCloud2 probe;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, data_type = -1;
    unsigned int data_offset = 0;
    if (reader.readHeader(path.string(), probe, origin, orientation, version, data_type,
                          data_offset) != 0 ||
        probe.width != header.width || probe.height != header.height ||
        data_type != header.data_type || data_offset != header.data_offset) {
      throw InputError(FileProblem(
          path, "a PCD header PCL reads as written: it declares " + std::to_string(header.width) +
                    " x " + std::to_string(header.height) + " points, PCL reads " +
                    std::to_string(probe.width) + " x " + std::to_string(probe.height)));
    }
    result = reader.read(path.string(), blob);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError(FileProblem(path, std::string("a readable PCD file (") + error.what() + ")"));
  }
  if (result != 0) throw InputError(FileProblem(path, "a readable PCD file"));
  std::vector<Problem> problems;
  for (const std::string& name : kFields) {
    const bool present = std::any_of(blob.fields.begin(), blob.fields.end(),
                                     [&](const pcl::PCLPointField& f) { return f.name == name; });
    if (!present) problems.push_back(FileProblem(path, "a PCD field `" + name + "`"));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  // PCL's parser and the check above must agree on the size, or PCL's conversion indexes a
  // cloud it sized differently (a header broken by 60 blank lines made PCL read 0 points and
  // the conversion index the empty cloud).
  if (blob.width != header.width || blob.height != header.height ||
      blob.data.size() != static_cast<std::size_t>(blob.width) * blob.height * blob.point_step) {
    throw InputError(FileProblem(
        path, "a PCD header PCL reads as written: it declares " + std::to_string(header.width) +
                  " x " + std::to_string(header.height) + " points, PCL read " +
                  std::to_string(blob.width) + " x " + std::to_string(blob.height)));
  }
  pcl::PointCloud<PcdLaserPoint> cloud;
  if (!blob.data.empty()) pcl::fromPCLPointCloud2(blob, cloud);

  LaserScan scan;
  scan.width = static_cast<int>(cloud.width);
  scan.height = static_cast<int>(cloud.height);
  scan.points.resize(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const PcdLaserPoint& in = cloud.points[i];
    LaserPoint& out = scan.points[i];
    out.xyz = Eigen::Vector3f(in.x, in.y, in.z);
    out.instance_id = in.label;
    out.class_id = in.class_id;
    out.range = in.range;
    out.true_range = in.true_range;
    out.origin = Eigen::Vector3f(in.ox, in.oy, in.oz);
    out.direction = Eigen::Vector3f(in.dx, in.dy, in.dz);
    out.time = in.time;
    if (in.status > static_cast<std::uint8_t>(LaserReturn::kMaxRange)) {
      throw InputError(FileProblem(path, "status values 0-3 (point " + std::to_string(i) + ")"));
    }
    out.status = static_cast<LaserReturn>(in.status);
  }
  // What the file holds must be a scan the writer could have written: the rest of semloc relies
  // on LaserScan's invariants (a point where its beam says).
  const std::string violations = scan.Validate();
  if (!violations.empty()) {
    throw InputError(FileProblem(
        path, "a consistent laser scan; " + violations.substr(0, violations.find('\n'))));
  }
  return scan;
}

}  // namespace semloc
