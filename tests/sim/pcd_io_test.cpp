#include "core/pcd_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "core/error.h"
#include "sim/laser.h"
#include "tests/support/box_room.h"

namespace semloc {
namespace {

using sim::testing::TempDir;
using ::testing::HasSubstr;

using sim::testing::CountDifferingPoints;
using sim::testing::SameBits;

// A scan with hits on structure, dropouts (NaN points), spurious max-range readings and beams
// out of range (+inf), fired while moving so that origins and times vary.
LaserScan MixedScan() {
  const sim::World world(sim::testing::BoxRoomScene());
  const sim::LaserScanner scanner(world);
  TiltingLaserModel model;
  model.range.max_range_m = 3.0;
  model.noise = LaserNoise{.range_sigma_m = 0.01,
                           .dropout_probability = 0.1,
                           .max_range_probability = 0.05,
                           .angular_jitter_sigma = 0.001};
  std::mt19937_64 rng(9);
  return scanner.Scan(model, Pose2{.x = 1.0, .y = 1.0, .yaw = 0.2},
                      Pose2{.x = 1.5, .y = 1.2, .yaw = 0.4}, rng);
}

TEST(LaserScanPcd, RoundTripsEveryFieldBitForBit) {
  const LaserScan scan = MixedScan();
  int statuses[4] = {0, 0, 0, 0};
  for (const LaserPoint& p : scan.points) ++statuses[static_cast<int>(p.status)];
  for (int count : statuses) ASSERT_GT(count, 0);  // every kind of beam is present.

  const std::filesystem::path path = TempDir("pcd") / "scan.pcd";
  WriteLaserScanPcd(path, scan);
  const LaserScan read = ReadLaserScanPcd(path);
  ASSERT_EQ(read.width, scan.width);
  ASSERT_EQ(read.height, scan.height);
  ASSERT_EQ(read.points.size(), scan.points.size());
  EXPECT_EQ(CountDifferingPoints(scan, read), 0);
}

TEST(LaserScanPcd, KeepsLandmarkLabels) {
  LaserScan scan;
  scan.width = 2;
  scan.height = 1;
  scan.points.resize(2);
  scan.points[0] = LaserPoint{.xyz = {1, 0, 0.5f},
                              .range = 1.0f,
                              .true_range = 1.0f,
                              .origin = {0, 0, 0.5f},
                              .direction = {1, 0, 0},
                              .instance_id = 17,
                              .class_id = 3,
                              .time = 0.25f,
                              .status = LaserReturn::kHit};
  const std::filesystem::path path = TempDir("labels") / "scan.pcd";
  WriteLaserScanPcd(path, scan);
  const LaserScan read = ReadLaserScanPcd(path);
  EXPECT_EQ(read.points[0].instance_id, 17u);
  EXPECT_EQ(read.points[0].class_id, 3u);
  EXPECT_EQ(read.points[1].status, LaserReturn::kNoHit);
  std::ifstream file(path, std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(file)), {});
  EXPECT_THAT(header, HasSubstr("FIELDS x y z label class_id range true_range"));
  EXPECT_THAT(header, HasSubstr("DATA binary"));
}

TEST(LaserScanPcd, ReadsAsAPclPointXyzlCloud) {
  const LaserScan scan = MixedScan();
  const std::filesystem::path path = TempDir("xyzl") / "scan.pcd";
  WriteLaserScanPcd(path, scan);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), cloud), 0);
  ASSERT_EQ(cloud.width, static_cast<std::uint32_t>(scan.width));
  ASSERT_EQ(cloud.height, static_cast<std::uint32_t>(scan.height));
  EXPECT_FALSE(cloud.is_dense);  // dropouts are NaN points.
  int differing = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const LaserPoint& p = scan.points[i];
    const pcl::PointXYZL& q = cloud.points[i];
    const bool same = SameBits(p.xyz.x(), q.x) && SameBits(p.xyz.y(), q.y) &&
                      SameBits(p.xyz.z(), q.z) && p.instance_id == q.label;
    differing += same ? 0 : 1;
  }
  EXPECT_EQ(differing, 0);
}

TEST(LaserScanPcd, OpensWithPclsOwnPcd2Ply) {
  const char* tool = "/usr/bin/pcl_pcd2ply";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << tool << " not installed (pcl-tools)";
  const std::filesystem::path dir = TempDir("pcd2ply");
  WriteLaserScanPcd(dir / "scan.pcd", MixedScan());
  const std::string command = std::string(tool) + " " + (dir / "scan.pcd").string() + " " +
                              (dir / "scan.ply").string() + " > " + (dir / "log.txt").string() +
                              " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream ply(dir / "scan.ply", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(ply)), {});
  EXPECT_EQ(text.rfind("ply", 0), 0u);
  EXPECT_THAT(text, HasSubstr("property uint label"));
}

TEST(LaserScanPcd, RejectsAFileWithoutTheLaserFields) {
  const std::filesystem::path path = TempDir("plain") / "plain.pcd";
  std::ofstream(path) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                         "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\n"
                         "DATA ascii\n1 2 3\n";
  try {
    ReadLaserScanPcd(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("plain.pcd"));
    EXPECT_THAT(error.what(), HasSubstr("a PCD field `label`"));
  }
  EXPECT_THROW(ReadLaserScanPcd(path.parent_path() / "missing.pcd"), InputError);
}

// A header claiming two billion points is refused from the header, before PCL allocates for
// them (it threw std::bad_alloc after trying).
TEST(LaserScanPcd, RefusesAHeaderClaimingMorePointsThanTheFileHolds) {
  const std::filesystem::path path = TempDir("liar") / "liar.pcd";
  WriteLaserScanPcd(path, MixedScan());
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t width = text.find("WIDTH "), points = text.find("POINTS ");
  ASSERT_NE(width, std::string::npos);
  ASSERT_NE(points, std::string::npos);
  text.replace(points, text.find('\n', points) - points, "POINTS 2000000000");
  text.replace(width, text.find('\n', width) - width, "WIDTH 2000000000");
  std::ofstream(path, std::ios::binary) << text;
  try {
    ReadLaserScanPcd(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("liar.pcd"));
    EXPECT_THAT(error.what(), HasSubstr("at most 10000000 points, and no more than the file "
                                        "holds: its header says"));
  }
}

// The message ReadLaserScanPcd gives for a file holding `text`, or "" if it reads.
std::string PcdError(const std::string& name, const std::string& text) {
  const std::filesystem::path path = TempDir("header") / name;
  std::ofstream(path, std::ios::binary) << text;
  try {
    ReadLaserScanPcd(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Found by fuzz/pcd_fuzzer: PCL's reader dereferenced a null pointer on an empty file.
TEST(LaserScanPcd, RefusesAnEmptyFile) {
  const std::string error = PcdError("empty.pcd", "");
  EXPECT_THAT(error, HasSubstr("empty.pcd"));
  EXPECT_THAT(error, HasSubstr("a PCD header ending in a DATA line within 64 lines"));
}

TEST(LaserScanPcd, RefusesAHeaderWithMismatchedFieldLists) {
  const std::string error = PcdError("lists.pcd",
                                     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\n"
                                     "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_THAT(error, HasSubstr("as many SIZE, TYPE and COUNT values as FIELDS (3); found 2, 3 "
                               "and 3"));
}

// Found by fuzz/pcd_fuzzer: a COUNT of -1 was read as no COUNT line (every count 1) while PCL
// took it as written and read past the end of its buffer.
TEST(LaserScanPcd, RefusesACountThatIsNotAWholeNumber) {
  const std::string error =
      PcdError("count.pcd",
               "FIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT -1 1\nWIDTH 1\nHEIGHT 1\n"
               "POINTS 1\nDATA ascii\n1 2\n");
  EXPECT_THAT(error, HasSubstr("COUNT values that are whole numbers; found `-1`"));
}

TEST(LaserScanPcd, RefusesPointsThatAreNotWidthTimesHeight) {
  const std::string error = PcdError("points.pcd",
                                     "FIELDS x\nSIZE 4\nTYPE F\nWIDTH 2\nHEIGHT 1\nPOINTS 3\n"
                                     "DATA ascii\n1\n2\n3\n");
  EXPECT_THAT(error, HasSubstr("WIDTH x HEIGHT = POINTS; found 2 x 1 and 3"));
}

TEST(LaserScanPcd, RefusesAHeaderLineOutOfOrder) {
  const std::string error = PcdError("order.pcd", "FIELDS x\nWIDTH 1\nSIZE 4\nDATA ascii\n1\n");
  EXPECT_THAT(error, HasSubstr("line 3 starts `SIZE`"));
}

// Found by fuzz/pcd_fuzzer: PCL's header parser reads on past DATA while lines start with a
// keyword, so point data reading "FIELDS ..." became the header (and a 17 PB allocation).
TEST(LaserScanPcd, RefusesDataThatReadsAsAHeaderLine) {
  const std::string error = PcdError("keyword_data.pcd",
                                     "FIELDS x\nSIZE 4\nTYPE F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
                                     "DATA ascii\n\n# x\nFIELDS a b\n1\n");
  EXPECT_THAT(error, HasSubstr("a line of it reads as a header keyword"));
}

// Found by fuzz/pcd_fuzzer: a flipped byte in a point's range was read back as a scan whose
// point is not where its beam says.
TEST(LaserScanPcd, RefusesAPointOffItsBeam) {
  const std::filesystem::path path = TempDir("off_beam") / "scan.pcd";
  WriteLaserScanPcd(path, MixedScan());
  const LaserScan read = ReadLaserScanPcd(path);
  int finite = -1;
  for (std::size_t i = 0; i < read.points.size() && finite < 0; ++i) {
    if (std::isfinite(read.points[i].range)) finite = static_cast<int>(i);
  }
  ASSERT_GE(finite, 0);
  // Written unchecked: the writer refuses an inconsistent scan, so bypass it through PCL.
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  ASSERT_EQ(reader.read(path.string(), blob), 0);
  float* x = reinterpret_cast<float*>(blob.data.data() + finite * blob.point_step);
  *x += 1.0f;
  pcl::PCDWriter writer;
  ASSERT_EQ(writer.writeBinary(path.string(), blob), 0);
  try {
    ReadLaserScanPcd(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(),
                HasSubstr("a consistent laser scan; LaserScan: points[" + std::to_string(finite) +
                          "].xyz is not origin + range * direction"));
  }
}

TEST(LaserScanPcd, RefusesAnInconsistentScan) {
  LaserScan scan;
  scan.width = 3;
  scan.height = 1;
  scan.points.resize(2);
  EXPECT_THROW(WriteLaserScanPcd(TempDir("bad") / "bad.pcd", scan), InputError);
}

}  // namespace
}  // namespace semloc
