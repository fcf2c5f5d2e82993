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
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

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

namespace {

// The first number of `words`, or nullopt; `words` fails on anything but digits.
std::optional<std::uintmax_t> ReadCount(std::istringstream& words) {
  std::string token;
  if (!(words >> token) || token.empty() || token.size() > 19 ||
      token.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return std::stoull(token);
}

// What a checked header declares.
struct PcdHeaderSize {
  std::uintmax_t width = 0;
  std::uintmax_t height = 0;
};

// PCL's header parser does not stop at DATA: it goes on reading lines (skipping empty ones and
// comments) for as long as they start with a header keyword, so data whose bytes read as one
// ("\nFIELDS ...") is parsed as header, with sizes taken from the point data (a fuzzed file made
// it allocate 17 PB). Emulates that scan from the end of the header, to the first line that is
// not empty, a comment or a keyword.
bool DataLooksLikeHeader(std::ifstream& in, std::uintmax_t header_bytes) {
  const char* const kKeywords[] = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                                   "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  in.clear();
  in.seekg(static_cast<std::streamoff>(header_bytes));
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(" \t\r\n\v\f");
    if (start == std::string::npos) continue;
    if (line[start] == '#') continue;
    for (const char* keyword : kKeywords) {
      if (line.compare(start, std::strlen(keyword), keyword) == 0) return true;
    }
    break;
  }
  in.clear();
  return false;
}

// Checks the header of a PCD file completely before PCL reads it, because PCL's reader trusts
// the header (an empty file or one without a DATA line crashed it; a claim of two billion
// points made it allocate them): every keyword known and in PCL's order, FIELDS/SIZE/TYPE/COUNT
// of equal length with sizes 1, 2, 4 or 8 and types I, U or F, WIDTH x HEIGHT = POINTS at most
// kMaxPcdPoints, and a body that can hold them (binary: every byte; compressed: its own size
// header; ASCII: two characters a point). Returns the declared size. Throws InputError naming
// the file and every problem.
PcdHeaderSize CheckPcdHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(FileProblem(path, "a readable PCD file (cannot open it)"));
  const std::vector<std::string> kKeywords = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::vector<Problem> problems;
  auto problem = [&](const std::string& what) { problems.push_back(FileProblem(path, what)); };
  std::vector<std::string> fields, types;
  std::vector<std::uintmax_t> sizes, counts;
  std::optional<std::uintmax_t> width, height, points;
  bool has_counts = false;
  std::string data, line;
  std::uintmax_t header_bytes = 0;
  std::size_t last_keyword = 0;
  for (int lines = 0; data.empty() && lines < 64 && std::getline(in, line); ++lines) {
    header_bytes += line.size() + 1;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    const auto known = std::find(kKeywords.begin(), kKeywords.end(), key);
    if (known == kKeywords.end() ||
        static_cast<std::size_t>(known - kKeywords.begin()) < last_keyword) {
      problem(
          "a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, "
          "POINTS, DATA, in that order); line " +
          std::to_string(lines + 1) + " starts `" + key.substr(0, 40) + "`");
      break;
    }
    last_keyword = known - kKeywords.begin();
    std::string word;
    if (key == "FIELDS") {
      while (words >> word) fields.push_back(word);
    } else if (key == "TYPE") {
      while (words >> word) types.push_back(word);
    } else if (key == "SIZE" || key == "COUNT") {
      std::vector<std::uintmax_t>& list = key == "SIZE" ? sizes : counts;
      has_counts = has_counts || key == "COUNT";
      for (std::string word; words >> word;) {
        std::istringstream one(word);
        const auto value = ReadCount(one);
        if (!value) {
          problem(key + " values that are whole numbers; found `" + word.substr(0, 40) + "`");
          break;
        }
        list.push_back(*value);
      }
    } else if (key == "WIDTH") {
      width = ReadCount(words);
    } else if (key == "HEIGHT") {
      height = ReadCount(words);
    } else if (key == "POINTS") {
      points = ReadCount(words);
    } else if (key == "DATA") {
      words >> data;
      if (data.empty()) data = "(none)";
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  if (data.empty()) problem("a PCD header ending in a DATA line within 64 lines");
  if (data != "ascii" && data != "binary" && data != "binary_compressed" && !data.empty()) {
    problem("DATA ascii, binary or binary_compressed; found `" + data.substr(0, 40) + "`");
  }
  if (fields.empty()) problem("a FIELDS line naming at least one field");
  if (!has_counts) counts.assign(fields.size(), 1);
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      counts.size() != fields.size()) {
    problem("as many SIZE, TYPE and COUNT values as FIELDS (" + std::to_string(fields.size()) +
            "); found " + std::to_string(sizes.size()) + ", " + std::to_string(types.size()) +
            " and " + std::to_string(counts.size()));
  }
  std::uintmax_t point_step = 0;
  for (std::size_t i = 0;
       i < fields.size() && i < sizes.size() && i < types.size() && i < counts.size(); ++i) {
    const std::uintmax_t size = sizes[i];
    if ((size != 1 && size != 2 && size != 4 && size != 8) ||
        (types[i] != "I" && types[i] != "U" && types[i] != "F") || (types[i] == "F" && size < 4) ||
        counts[i] < 1 || counts[i] > 1024) {
      problem("field `" + fields[i].substr(0, 40) +
              "`: SIZE 1, 2, 4 or 8 (4 or 8 for TYPE F), "
              "TYPE I, U or F and COUNT 1 to 1024");
    }
    point_step += std::min<std::uintmax_t>(size, 8) * std::min<std::uintmax_t>(counts[i], 1024);
  }
  const auto limit = static_cast<std::uintmax_t>(kMaxPcdPoints);
  if (!width || !height || !points) {
    problem("WIDTH, HEIGHT and POINTS lines, each a whole number");
  } else if (*width <= limit && *height <= limit && *width * *height != *points) {
    problem("WIDTH x HEIGHT = POINTS; found " + std::to_string(*width) + " x " +
            std::to_string(*height) + " and " + std::to_string(*points));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::uintmax_t body = ec ? 0 : bytes - std::min(bytes, header_bytes);
  bool fits = *points <= limit && *width <= limit && *height <= limit;
  if (fits && data == "binary") fits = *points * point_step <= body;
  if (fits && data == "ascii") fits = *points <= body / 2;
  if (fits && data == "binary_compressed") {
    std::uint32_t sizes_of_data[2] = {0, 0};  // compressed, uncompressed.
    in.read(reinterpret_cast<char*>(sizes_of_data), sizeof(sizes_of_data));
    fits = in.gcount() == sizeof(sizes_of_data) &&
           sizes_of_data[0] <= body - sizeof(sizes_of_data) &&
           sizes_of_data[1] == *points * point_step;
  }
  if (fits && DataLooksLikeHeader(in, header_bytes)) {
    throw InputError(FileProblem(path,
                                 "point data after the DATA line; a line of it reads as a "
                                 "header keyword, which PCL's reader would parse as one"));
  }
  if (!fits) {
    throw InputError(FileProblem(path, "at most " + std::to_string(kMaxPcdPoints) +
                                           " points, and no more than the file holds: its header "
                                           "says " +
                                           std::to_string(*points) + " in " +
                                           std::to_string(bytes) + " bytes"));
  }
  return {*width, *height};
}

}  // namespace

LaserScan ReadLaserScanPcd(const std::filesystem::path& path) {
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  int result = -1;
  PcdHeaderSize header;
  try {
    header = CheckPcdHeader(path);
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
