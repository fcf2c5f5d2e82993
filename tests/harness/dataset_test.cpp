#include "core/dataset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli.h"
#include "core/angles.h"
#include "core/annotations.h"
#include "core/error.h"
#include "core/random.h"
#include "harness/dataset_job.h"
#include "scenes/scene.h"
#include "sim/degradation.h"
#include "sim/laser.h"
#include "sim/robot.h"
#include "sim/simulator.h"
#include "tests/support/run_cli.h"

extern char** environ;

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = SEMLOC_SOURCE_DIR;
const std::string kDatasetStation = kSource + "/scenes/station.yaml";
const std::string kStationLasers = kSource + "/tests/harness/data/station_lasers.yaml";
constexpr int kFrames = 10;
constexpr int kWidth = 256;
constexpr int kHeight = 64;
constexpr std::uint64_t kSeed = 7;

using ::semloc::test_support::CliResult;
using ::semloc::test_support::RunSemloc;

std::vector<std::string> DatasetArgs(const std::string& scene, const fs::path& out) {
  return {"dataset",  scene,
          "--out",    out.string(),
          "--frames", std::to_string(kFrames),
          "--seed",   std::to_string(kSeed),
          "--width",  std::to_string(kWidth),
          "--height", std::to_string(kHeight)};
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every regular file under `dir` (relative path -> bytes).
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  }
  return files;
}

std::string ReaderError(const fs::path& dir) {
  try {
    DatasetReader reader(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The datasets the tests look at: the station with three lasers, unsharded ("full") and as
// two shards ("shard0", "shard1"). Each is written on first use, once per process, because
// ctest runs every test in a process of its own and most need only "full".
class DatasetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ =
        new fs::path(fs::temp_directory_path() / ("semloc_harness_" + std::to_string(getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path Dir(const std::string& name) {
    const fs::path dir = *root_ / name;
    const std::map<std::string, std::vector<std::string>> generated = {
        {"full", {}}, {"shard0", {"--shard", "0/2"}}, {"shard1", {"--shard", "1/2"}}};
    if (generated.count(name) && !fs::exists(dir)) {
      std::vector<std::string> args = DatasetArgs(kStationLasers, dir);
      args.insert(args.end(), generated.at(name).begin(), generated.at(name).end());
      const CliResult r = RunSemloc(args);
      EXPECT_EQ(r.status, cli::kExitOk) << r.err;
    }
    return dir;
  }

  static fs::path* root_;
};

fs::path* DatasetTest::root_ = nullptr;

TEST_F(DatasetTest, ShippedStationWithTenFramesIsReadBackFrameByFrame) {
  const fs::path dir = Dir("station");
  const CliResult r = RunSemloc(DatasetArgs(kDatasetStation, dir));
  ASSERT_EQ(r.status, cli::kExitOk) << r.err;
  EXPECT_THAT(r.out, HasSubstr("10 of 10 frames"));
  const DatasetReader reader(dir);
  EXPECT_EQ(reader.meta().scene_name, "station-main-hall");
  EXPECT_EQ(reader.num_frames(), kFrames);
  // The shipped station's robot carries one planar scanner (270 deg at 0.25 deg: 1081 beams).
  ASSERT_EQ(reader.meta().lasers.size(), 1u);
  EXPECT_TRUE(fs::exists(dir / "scan" / "000009.pcd"));
  for (int i = 0; i < reader.num_frames(); ++i) {
    const Frame frame = reader.ReadFrame(i);
    ASSERT_EQ(frame.scans.size(), 1u);
    EXPECT_EQ(frame.scans[0].points.size(), 1081u);
    EXPECT_EQ(frame.panorama.rgb.width, kWidth);
    EXPECT_EQ(frame.panorama.instance_id.height, kHeight);
    EXPECT_EQ(frame.panorama.Validate(), "");
  }
}

// The reader gives back exactly what a live simulation of the same scene, poses and seed
// produces: every pixel of range, class and instance (and rgb while undegraded), every laser
// point, the annotations as annotations.json holds them, and the ground-truth poses.
TEST_F(DatasetTest, ReaderReturnsExactlyWhatTheLiveSimulationProduces) {
  const DatasetReader reader(Dir("full"));
  ASSERT_EQ(reader.num_frames(), kFrames);
  ASSERT_EQ(reader.meta().lasers.size(), 3u);
  EXPECT_EQ(reader.meta().lasers[0].folder, "scan");
  EXPECT_EQ(reader.meta().lasers[1].folder, "scan_3d");
  EXPECT_EQ(reader.meta().lasers[2].folder, "scan_tilting");
  EXPECT_FALSE(reader.meta().degradation.empty());

  const scenes::SceneDescription scene = scenes::LoadScene(kStationLasers);
  const sim::RobotPath path = sim::DriveTrajectory(scene);
  sim::Simulator simulator(scene);
  const sim::LaserScanner scanner(simulator.world());
  const std::vector<DatasetLaser> lasers = DatasetLasersOf(
      &*scene.sensors.laser_2d, &*scene.sensors.laser_3d, &*scene.sensors.tilting_laser);
  PanoramaCamera camera = scene.sensors.panorama;
  camera.width = kWidth;
  camera.height = kHeight;
  EXPECT_EQ(reader.object_map().landmarks.size(), simulator.object_map().landmarks.size());
  EXPECT_EQ(reader.object_map().class_names, simulator.object_map().class_names);

  for (int i = 0; i < kFrames; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const Frame frame = reader.ReadFrame(i);
    const Pose2 truth = path.frames[i].T_world_robot;
    EXPECT_NEAR(frame.T_world_robot.x, truth.x, 1e-9);
    EXPECT_NEAR(frame.T_world_robot.y, truth.y, 1e-9);
    EXPECT_NEAR(AngleDifference(frame.T_world_robot.yaw, truth.yaw), 0.0, 1e-8);
    EXPECT_NEAR(frame.timestamp, path.frames[i].timestamp, 1e-6);

    const sim::RenderedFrame live = simulator.Render(truth, camera);
    EXPECT_TRUE(frame.panorama.range == live.panorama.range);
    EXPECT_TRUE(frame.panorama.class_id == live.panorama.class_id);
    EXPECT_TRUE(frame.panorama.instance_id == live.panorama.instance_id);
    EXPECT_EQ(AnnotationsToJson(frame.annotations), AnnotationsToJson(live.annotations));

    std::mt19937_64 rng(DeriveSeed(kSeed, streams::kFrame, i));
    ASSERT_EQ(frame.scans.size(), 3u);
    for (size_t k = 0; k < frame.scans.size(); ++k) {
      SCOPED_TRACE(reader.meta().lasers[k].folder);
      // The scene's own models: meta.json's degrees (6 decimals) need not give back the same
      // doubles as the defaults in core/laser_model.h.
      const LaserModel& model = lasers[k].model;
      const double duration = std::visit([](const auto& m) { return m.ScanDuration(); }, model);
      // The pose at the end of the sweep, found the way the job does (exact drive or turn).
      Pose2 end = path.odometry_poses.back();
      const double t_end = path.frames[i].timestamp + duration;
      for (size_t j = 1; j < path.odometry.size(); ++j) {
        if (path.odometry[j].timestamp >= t_end) {
          end = PredictMotion(path.odometry_poses[j - 1], path.odometry[j].v, path.odometry[j].w,
                              t_end - path.odometry[j - 1].timestamp);
          break;
        }
      }
      const LaserScan expected =
          std::visit([&](const auto& m) { return scanner.Scan(m, truth, end, rng); }, model);
      const LaserScan& got = frame.scans[k];
      ASSERT_EQ(got.width, expected.width);
      ASSERT_EQ(got.height, expected.height);
      int differing = 0;
      for (size_t p = 0; p < got.points.size(); ++p) {
        const LaserPoint& a = got.points[p];
        const LaserPoint& b = expected.points[p];
        const bool same_xyz =
            (a.xyz.array() == b.xyz.array() || (a.xyz.array().isNaN() && b.xyz.array().isNaN()))
                .all();
        const bool same_range = a.range == b.range || (std::isnan(a.range) && std::isnan(b.range));
        differing += !(same_xyz && same_range && a.instance_id == b.instance_id &&
                       a.class_id == b.class_id && a.status == b.status && a.time == b.time &&
                       a.origin == b.origin && a.direction == b.direction);
      }
      EXPECT_EQ(differing, 0);
      EXPECT_GT(got.NumHits(), got.width * got.height / 4);
    }
    // The frame's generator continues into the degradations, driven by the speeds right after
    // the frame.
    const size_t next = std::min(path.frames[i].odometry_index + 1, path.odometry.size() - 1);
    Panorama degraded = live.panorama;
    sim::ApplyDegradations(scene.degradations,
                           sim::CameraMotion{.linear_speed = path.odometry[next].v,
                                             .angular_speed = path.odometry[next].w},
                           rng, degraded);
    EXPECT_TRUE(frame.panorama.rgb == degraded.rgb);
    EXPECT_FALSE(frame.panorama.rgb == live.panorama.rgb) << "the station's degradations apply";
  }
}

TEST_F(DatasetTest, OdometryOfEachFrameEndsAtItsTimestampAndStartsAfterThePrevious) {
  const DatasetReader reader(Dir("full"));
  size_t total = 0;
  for (int i = 0; i < reader.num_frames(); ++i) {
    const std::vector<OdometrySample> readings = reader.OdometryOfFrame(i);
    ASSERT_FALSE(readings.empty());
    EXPECT_NEAR(readings.back().timestamp, reader.ground_truth()[i].timestamp, 1e-6);
    total += readings.size();
  }
  EXPECT_EQ(total, reader.odometry().size());
  // The noisy readings of a 1 m/s drive stay within 5 sigma (0.02 m/s) of it.
  for (size_t k = 1; k < reader.odometry().size(); ++k) {
    EXPECT_NEAR(reader.odometry()[k].v, 1.0, 0.1) << k;
  }
}

TEST_F(DatasetTest, PcdFilesOpenWithPclsOwnCommandLineTool) {
  if (std::system("command -v pcl_pcd2ply > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "pcl_pcd2ply (Debian pcl-tools) not installed";
  }
  const DatasetReader reader(Dir("full"));
  for (const DatasetLaser& laser : reader.meta().lasers) {
    const fs::path pcd = Dir("full") / laser.folder / "000003.pcd";
    const fs::path ply = Dir("full") / ("converted_" + laser.folder + ".ply");
    const std::string command =
        "pcl_pcd2ply '" + pcd.string() + "' '" + ply.string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string text = ReadFile(ply);
    const LaserScan scan = reader.ReadFrame(3).scans[&laser - &reader.meta().lasers[0]];
    // PCL writes every point of the organized cloud (NaNs included) as a vertex.
    EXPECT_THAT(text.substr(0, 400),
                HasSubstr("element vertex " + std::to_string(scan.width * scan.height)));
    fs::remove(ply);
  }
}

TEST_F(DatasetTest, GroundTruthIsValidTumWithOneIncreasingStampPerFrame) {
  std::istringstream lines(ReadFile(Dir("full") / "groundtruth.txt"));
  int poses = 0;
  double previous = -1.0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;  // TUM tools skip '#' comment lines.
    std::istringstream fields(line);
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    ASSERT_TRUE(fields.eof()) << line;
    ASSERT_EQ(v.size(), 8u) << line;
    EXPECT_GT(v[0], previous) << line;
    previous = v[0];
    EXPECT_DOUBLE_EQ(v[3], 1.6) << "tz is the camera height";
    EXPECT_NEAR(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7], 1.0, 1e-8) << line;
    ++poses;
  }
  EXPECT_EQ(poses, kFrames);
}

TEST_F(DatasetTest, TwoShardsTogetherEqualTheUnshardedDatasetByteForByte) {
  const auto full = Snapshot(Dir("full"));
  const auto shard0 = Snapshot(Dir("shard0"));
  const auto shard1 = Snapshot(Dir("shard1"));
  // The per-dataset files are the same in both shards, so the copy order does not matter.
  for (const char* common :
       {"meta.json", "scene.yaml", "map.json", "groundtruth.txt", "odometry.txt"}) {
    ASSERT_TRUE(shard0.count(common) && shard1.count(common)) << common;
    EXPECT_EQ(shard0.at(common), shard1.at(common)) << common;
  }
  EXPECT_TRUE(shard0.count("rgb/000000.png") && !shard0.count("rgb/000001.png"));
  EXPECT_TRUE(shard1.count("rgb/000001.png") && !shard1.count("rgb/000000.png"));

  // The documented merge: copy both shard folders into one.
  const fs::path merged = Dir("merged");
  for (const char* shard : {"shard0", "shard1"}) {
    fs::copy(Dir(shard), merged,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  const auto merged_files = Snapshot(merged);
  ASSERT_EQ(merged_files.size(), full.size());
  for (const auto& [name, bytes] : full) {
    ASSERT_TRUE(merged_files.count(name)) << name;
    EXPECT_TRUE(merged_files.at(name) == bytes) << name;
  }
  EXPECT_EQ(DatasetReader(merged).num_frames(), kFrames);
}

TEST_F(DatasetTest, OneShardAloneIsRejectedNamingAMissingFrameFile) {
  EXPECT_THAT(ReaderError(Dir("shard1")), HasSubstr("rgb/000000.png: missing: frame 0 of 10"));
}

TEST_F(DatasetTest, SecondRunIntoTheSameFolderWithoutForceExitsTwoAndChangesNothing) {
  const auto before = Snapshot(Dir("full"));
  const CliResult r = RunSemloc(DatasetArgs(kStationLasers, Dir("full")));
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--out = " + Dir("full").string()));
  EXPECT_THAT(r.err, HasSubstr("not empty"));
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_TRUE(Snapshot(Dir("full")) == before);
  for (const auto& e : fs::directory_iterator(Dir("full").parent_path())) {
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(".partial-")));
  }
}

TEST_F(DatasetTest, ForceReplacesAnExistingDataset) {
  const fs::path dir = Dir("forced");
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old" / "stale.txt") << "stale";
  std::vector<std::string> args = {"dataset", kDatasetStation, "--out", dir.string(), "--frames",
                                   "2",       "--width",       "64",    "--height",   "16",
                                   "--force"};
  const CliResult r = RunSemloc(args);
  ASSERT_EQ(r.status, cli::kExitOk) << r.err;
  EXPECT_FALSE(fs::exists(dir / "old"));
  EXPECT_EQ(DatasetReader(dir).num_frames(), 2);
}

TEST_F(DatasetTest, MoreFramesThanTheTrajectoryHasIsBadInputNamingTheFlag) {
  const fs::path dir = Dir("too_many");
  const CliResult r = RunSemloc(
      {"dataset", kDatasetStation, "--out", dir.string(), "--frames", "1000", "--width", "64"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--frames = 1000: expected at most 90"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(DatasetTest, MalformedShardIsBadInputNamingTheFlag) {
  const CliResult r =
      RunSemloc({"dataset", kDatasetStation, "--out", Dir("bad_shard").string(), "--shard", "2/2"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--shard = 2/2: expected I/N"));
}

TEST_F(DatasetTest, ReaderRejectsAFrameCountThatDisagreesWithGroundTruth) {
  const fs::path dir = Dir("bad_count");
  fs::copy(Dir("full"), dir, fs::copy_options::recursive);
  std::string meta = ReadFile(dir / "meta.json");
  meta.replace(meta.find("\"frames\": 10"), 12, "\"frames\": 11");
  std::ofstream(dir / "meta.json") << meta;
  EXPECT_THAT(ReaderError(dir),
              HasSubstr("groundtruth.txt: 10 poses: expected one pose per frame: meta.json says "
                        "11 frames"));
}

TEST_F(DatasetTest, ReaderRejectsAMissingFrameFileNamingIt) {
  const fs::path dir = Dir("missing_file");
  fs::copy(Dir("full"), dir, fs::copy_options::recursive);
  fs::remove(dir / "scan_3d" / "000004.pcd");
  EXPECT_THAT(ReaderError(dir), HasSubstr("scan_3d/000004.pcd: missing: frame 4 of 10"));
}

TEST_F(DatasetTest, ReaderRejectsAFolderWithoutMetaJson) {
  const fs::path dir = Dir("no_meta");
  fs::copy(Dir("full"), dir, fs::copy_options::recursive);
  fs::remove(dir / "meta.json");
  EXPECT_THAT(ReaderError(dir), HasSubstr("meta.json: missing"));
}

// The real binary in a child process, killed with SIGKILL as soon as its first frame is on
// disk: no DIR appears, and the temporary folder it leaves is rejected by the reader.
TEST_F(DatasetTest, WriterKilledPartWayLeavesNothingThatLooksLikeACompleteDataset) {
  const fs::path dir = Dir("killed");
  // Full-size panoramas of the whole path take many seconds: ample time to kill it midway.
  std::vector<std::string> args = {SEMLOC_BINARY, "dataset", kStationLasers, "--out", dir.string(),
                                   "--seed",      "3"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, SEMLOC_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  const fs::path partial =
      dir.parent_path() / (dir.filename().string() + ".partial-" + std::to_string(child));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool first_frame = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(partial / "annotations" / "000000.json")) {
      first_frame = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(first_frame) << "no frame appeared in " << partial;
  EXPECT_TRUE(WIFSIGNALED(status)) << "the writer finished before it was killed";

  EXPECT_FALSE(fs::exists(dir));
  ASSERT_TRUE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(partial / "meta.json"));
  EXPECT_THAT(ReaderError(partial), HasSubstr("meta.json: missing"));
  fs::remove_all(partial);
}

// The seeding scheme is a contract: a dataset written by an earlier version is reproduced by the
// same command. These files do not depend on rendering, so they are compared byte for byte with
// the ones `semloc dataset scenes/station.yaml --frames 6 --seed 3` wrote when they were pinned.
TEST(DatasetFormat, TheStationsOdometryGroundTruthAndMapArePinned) {
  const fs::path dir = fs::temp_directory_path() / ("semloc_pinned_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CliResult r = RunSemloc({"dataset", kDatasetStation, "--out", dir.string(), "--frames", "6",
                                 "--seed", "3", "--width", "64", "--height", "32"});
  ASSERT_EQ(r.status, cli::kExitOk) << r.err;
  const fs::path golden = fs::path(kSource) / "tests/harness/data/golden_station_seed3";
  for (const char* file : {"groundtruth.txt", "odometry.txt", "map.json"}) {
    EXPECT_EQ(ReadFile(dir / file), ReadFile(golden / file)) << file;
  }
  fs::remove_all(dir);
}

TEST(DatasetCli, HelpExplainsShardsAndTheirMerge) {
  const CliResult r = RunSemloc({"dataset", "--help"});
  EXPECT_EQ(r.status, cli::kExitOk);
  EXPECT_THAT(r.out, HasSubstr("--shard"));
  EXPECT_THAT(r.out, HasSubstr("cp -r"));
  EXPECT_THAT(r.out, HasSubstr("--force"));
}

TEST(DatasetFormat, TumLinesHaveFixedDecimalsAndAUnitQuaternionAboutZ) {
  const std::string text = GroundTruthToTum({{1.5, Pose2{10.0, -2.25, 1.5707963267948966}}}, 1.6);
  EXPECT_THAT(text, HasSubstr("\n1.500000 10.000000000 -2.250000000 1.600000000 0.000000000 "
                              "0.000000000 0.707106781 0.707106781\n"));
}

}  // namespace
}  // namespace semloc::harness
