#include "sim/episode.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "sim/degradation.h"
#include "sim/laser.h"
#include "sim/odometry.h"
#include "sim/robot.h"
#include "sim/settling.h"
#include "sim/simulator.h"

namespace semloc::sim {
namespace {

// The true pose at `t` seconds along the path: each odometry interval is a pure drive or a
// pure turn, which PredictMotion integrates exactly. Past the end the robot stands still.
Pose2 PoseAtTime(const RobotPath& path, double t) {
  const auto& odo = path.odometry;
  if (t <= odo.front().timestamp) return path.odometry_poses.front();
  if (t >= odo.back().timestamp) return path.odometry_poses.back();
  const auto it = std::lower_bound(
      odo.begin(), odo.end(), t, [](const OdometrySample& s, double v) { return s.timestamp < v; });
  const size_t k = static_cast<size_t>(it - odo.begin());  // odo[k-1].t < t <= odo[k].t
  return PredictMotion(path.odometry_poses[k - 1], odo[k].v, odo[k].w, t - odo[k - 1].timestamp);
}

// What the camera does during the frame's exposure (sim/degradation.h): the true speeds the
// robot holds right after the frame (the exposure starts at the frame).
CameraMotion CameraMotionAtFrame(const RobotPath& path, const RobotFrame& frame) {
  const size_t next = std::min(frame.odometry_index + 1, path.odometry.size() - 1);
  return CameraMotion{.linear_speed = path.odometry[next].v,
                      .motion_bearing = 0.0,
                      .angular_speed = path.odometry[next].w};
}

double ScanDuration(const LaserModel& model) {
  return std::visit([](const auto& m) { return m.ScanDuration(); }, model);
}

bool IsClosed(const scenes::TrajectorySpec& trajectory) {
  return (trajectory.waypoints.front() - trajectory.waypoints.back()).norm() < 0.01;
}

}  // namespace

std::string EpisodeOptions::Validate() const {
  std::ostringstream out;
  if (first_frame < 0) out << "EpisodeOptions.first_frame = " << first_frame << ": must be >= 0\n";
  if (num_steps < 0) {
    out << "EpisodeOptions.num_steps = " << num_steps << ": must be >= 0 (0 = to the end)\n";
  }
  if (num_steps > kMaxEpisodeSteps) {
    out << "EpisodeOptions.num_steps = " << num_steps << ": must be <= " << kMaxEpisodeSteps
        << "\n";
  }
  if (kidnap_step && (*kidnap_step < 2 || (num_steps > 0 && *kidnap_step > num_steps))) {
    out << "EpisodeOptions.kidnap_step = " << *kidnap_step << ": must be in [2, " << num_steps
        << "] (the number of steps)\n";
  }
  if (kidnap_jump_frames < 0) {
    out << "EpisodeOptions.kidnap_jump_frames = " << kidnap_jump_frames << ": must be >= 0\n";
  }
  if (width && *width <= 0) out << "EpisodeOptions.width = " << *width << ": must be > 0\n";
  if (height && *height <= 0) out << "EpisodeOptions.height = " << *height << ": must be > 0\n";
  return out.str();
}

struct Episode::Impl {
  EpisodeOptions options;
  scenes::SceneDescription scene;
  bool settled = false;
  RobotPath path;
  int n = 0;  // frames per lap.
  PanoramaCamera camera;
  DegradationModel degradation;
  std::vector<DatasetLaser> lasers;
  // Unwrapped trajectory frame of each step, and the clock shift a kidnapping introduced up to
  // it (the episode clock is the trajectory's continued over laps, minus the time skipped).
  std::vector<int> frames;
  std::vector<double> shift;
  // One lap's readings (the path's, plus the turn back to the start on a closed trajectory) and
  // its duration; measured[k] is lap k's log with its own noise, on lap 0's clock.
  std::vector<OdometrySample> lap_truth;
  double lap_duration = 0.0;
  std::vector<std::vector<OdometrySample>> measured;
  ObjectMap map;
  // Made with the first frame, so SetOutputs can still choose what the frames carry.
  std::unique_ptr<Simulator> simulator;
  std::unique_ptr<LaserScanner> scanner;
  int next_step = 1;

  void BuildLap();
  void Schedule(const scenes::SceneDescription& source);
  void MeasureLaps();
  double TimeOf(int unwrapped) const {
    return path.frames[unwrapped % n].timestamp + (unwrapped / n) * lap_duration;
  }
  // Frame::odometry of the transition from unwrapped frame u to u + 1, on the episode clock of
  // step index k (0-based) that starts it.
  std::vector<OdometrySample> Transition(int u, int k) const;
  Frame Make(int step);
  void StartSimulator() {
    simulator = std::make_unique<Simulator>(
        scene, SimulatorOptions{.compute_visible_fraction = options.visible_fraction});
    if (!lasers.empty() && options.cast_lasers) {
      scanner = std::make_unique<LaserScanner>(simulator->world());
    }
  }
};

void Episode::Impl::Schedule(const scenes::SceneDescription& source) {
  const int first = options.first_frame;
  const bool closed = IsClosed(*source.trajectory);
  const int steps = options.num_steps > 0 ? options.num_steps : n - first;
  const int jump = options.kidnap_jump_frames > 0 ? options.kidnap_jump_frames : n / 2;
  const int last = first + std::max(steps, 1) - 1 + (options.kidnap_step ? jump : 0);
  if (steps < 1 || (!closed && last >= n)) {
    throw InputError(Problem{
        .key = "EpisodeOptions.num_steps",
        .value = std::to_string(steps) + " from frame " + std::to_string(first),
        .expected = "at most " + std::to_string(n) +
                    " frames from the start frame (and kidnap jump): the "
                    "trajectory of " +
                    source.name + " has " + std::to_string(n) + " frames and is not closed"});
  }
  if (options.kidnap_step && *options.kidnap_step > steps) {
    throw InputError(
        Problem{.key = "EpisodeOptions.kidnap_step",
                .value = std::to_string(*options.kidnap_step),
                .expected = "must be in [2, " + std::to_string(steps) + "] (the number of steps)"});
  }
  for (int step = 1; step <= steps; ++step) {
    int f = step == 1 ? first : frames.back() + 1;
    double s = step == 1 ? 0.0 : shift.back();
    if (options.kidnap_step && step == *options.kidnap_step) {
      f += jump;
      s += TimeOf(f) - TimeOf(frames.back() + 1);
    }
    frames.push_back(f);
    shift.push_back(s);
  }
}

void Episode::Impl::BuildLap() {
  lap_truth = path.odometry;
  if (IsClosed(*scene.trajectory)) {
    // Turn on the spot from the path's final heading to frame 0's.
    const double turn_rate = 2.0 * scene.trajectory->speed_mps / scene.robot.wheel_base_m;
    const double turn =
        WrapAngle(path.frames[0].T_world_robot.yaw - path.odometry_poses.back().yaw);
    if (std::abs(turn) > 1e-9) {
      lap_truth.push_back({lap_truth.back().timestamp + std::abs(turn) / turn_rate, 0.0,
                           std::copysign(turn_rate, turn)});
    }
  }
  lap_duration = lap_truth.back().timestamp - lap_truth.front().timestamp;
}

void Episode::Impl::MeasureLaps() {
  const int laps = *std::max_element(frames.begin(), frames.end()) / n + 1;
  const OdometryModel& noise = scene.robot.odometry;
  for (int lap = 0; lap < laps; ++lap) {
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kOdometry, lap));
    measured.push_back(MeasureOdometry(lap_truth, noise, rng));
  }
}

std::vector<OdometrySample> Episode::Impl::Transition(int u, int k) const {
  const int i = u % n;
  const int lap = u / n;
  const size_t begin = path.frames[i].odometry_index;
  const size_t end = i + 1 < n ? path.frames[i + 1].odometry_index : lap_truth.size() - 1;
  std::vector<OdometrySample> readings(measured[lap].begin() + begin,
                                       measured[lap].begin() + end + 1);
  const double offset = lap * lap_duration - shift[k];
  if (offset != 0.0) {
    for (OdometrySample& r : readings) r.timestamp += offset;
  }
  return readings;
}

Frame Episode::Impl::Make(int step) {
  if (step < 1 || step > static_cast<int>(frames.size())) {
    throw std::out_of_range("Episode::FrameAt(" + std::to_string(step) + "): the episode has " +
                            std::to_string(frames.size()) + " steps");
  }
  const int k = step - 1;
  const int u = frames[k];
  const RobotFrame& robot_frame = path.frames[u % n];
  Frame frame;
  frame.index = u % n;
  frame.timestamp = TimeOf(u) - shift[k];
  frame.T_world_robot = robot_frame.T_world_robot;
  frame.teleported = options.kidnap_step && step == *options.kidnap_step;
  if (k > 0) frame.odometry = Transition(frames[k - 1], k - 1);

  if (!simulator) StartSimulator();
  RenderedFrame rendered = simulator->Render(frame.T_world_robot, camera);
  // Lasers first, then degradations, always in this order from the frame's own stream: the
  // frame's content is then the same whatever else the run does.
  std::mt19937_64 rng(DeriveSeed(options.seed, streams::kFrame, u));
  for (const DatasetLaser& laser : lasers) {
    if (!options.cast_lasers) {
      rng.discard(1);  // LaserScanner::Scan takes exactly one draw.
      continue;
    }
    const Pose2 end = PoseAtTime(path, robot_frame.timestamp + ScanDuration(laser.model));
    frame.scans.push_back(std::visit(
        [&](const auto& model) { return scanner->Scan(model, frame.T_world_robot, end, rng); },
        laser.model));
  }
  // Identity options draw nothing.
  if (options.degrade) {
    ApplyDegradations(degradation, CameraMotionAtFrame(path, robot_frame), rng, rendered.panorama);
  }
  frame.panorama = std::move(rendered.panorama);
  frame.annotations = std::move(rendered.annotations);
  if (options.render_camera && simulator->has_camera()) {
    RenderedCameraFrame image = simulator->RenderCamera(frame.T_world_robot);
    frame.camera = CameraFrame{.image = std::move(image.image),
                               .annotations = std::move(image.annotations),
                               .laser_depth_m = {}};
  }
  return frame;
}

Episode::Episode(const scenes::SceneDescription& input_scene, const EpisodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options.Validate());
  if (!input_scene.trajectory) {
    throw InputError(Problem{.file = input_scene.source_file.string(),
                             .key = "trajectory",
                             .value = "missing",
                             .expected = "an episode drives the scene's trajectory: expected "
                                         "waypoints"});
  }
  Impl& m = *impl_;
  m.options = options;
  m.scene = input_scene;
  if (!m.scene.clutter.empty()) {
    std::mt19937_64 rng(DeriveSeed(options.seed, streams::kSettling));
    m.scene = SettleClutter(m.scene, SettlingOptions{}, rng).scene;
    m.settled = true;
  }
  m.path = DriveTrajectory(m.scene);
  m.n = static_cast<int>(m.path.frames.size());
  m.BuildLap();
  m.Schedule(m.scene);
  m.MeasureLaps();

  m.camera = m.scene.sensors.panorama;
  if (options.width) m.camera.width = *options.width;
  if (options.height) m.camera.height = *options.height;
  ThrowIfInvalid(m.camera.Validate(), "panorama");
  m.degradation = options.degrade ? m.scene.degradations : DegradationModel{};
  ThrowIfInvalid(m.degradation.Validate(), "degradations");
  const auto& sensors = m.scene.sensors;
  m.lasers = DatasetLasersOf(sensors.laser_2d ? &*sensors.laser_2d : nullptr,
                             sensors.laser_3d ? &*sensors.laser_3d : nullptr,
                             sensors.tilting_laser ? &*sensors.tilting_laser : nullptr);

  m.map = m.scene.MakeObjectMap();
}

Episode::~Episode() = default;

std::optional<Frame> Episode::Next() {
  if (impl_->next_step > num_frames()) return std::nullopt;
  return impl_->Make(impl_->next_step++);
}

int Episode::num_frames() const { return static_cast<int>(impl_->frames.size()); }
const PanoramaCamera& Episode::camera() const { return impl_->camera; }
double Episode::camera_height_m() const { return impl_->scene.robot.camera_height_m; }
Frame Episode::FrameAt(int step) { return impl_->Make(step); }
const scenes::SceneDescription& Episode::scene() const { return impl_->scene; }
bool Episode::settled_clutter() const { return impl_->settled; }
const ObjectMap& Episode::object_map() const { return impl_->map; }

void Episode::SetOutputs(bool degrade, bool cast_lasers, bool visible_fraction) {
  Impl& m = *impl_;
  if (m.simulator) {
    throw std::logic_error(
        "Episode::SetOutputs after the first frame: the frames made so far "
        "would differ from the rest");
  }
  m.options.degrade = degrade;
  m.options.cast_lasers = cast_lasers;
  m.options.visible_fraction = visible_fraction;
  m.degradation = degrade ? m.scene.degradations : DegradationModel{};
  m.StartSimulator();  // now, so that the first frame costs what the others do.
}
const std::vector<DatasetLaser>& Episode::lasers() const { return impl_->lasers; }
int Episode::trajectory_frames() const { return impl_->n; }

std::vector<StampedPose> Episode::GroundTruth() const {
  const Impl& m = *impl_;
  std::vector<StampedPose> poses;
  for (size_t k = 0; k < m.frames.size(); ++k) {
    poses.push_back(
        {m.TimeOf(m.frames[k]) - m.shift[k], m.path.frames[m.frames[k] % m.n].T_world_robot});
  }
  return poses;
}

std::vector<OdometrySample> Episode::OdometryLog() const {
  const Impl& m = *impl_;
  std::vector<OdometrySample> log;
  for (size_t k = 0; k + 1 < m.frames.size(); ++k) {
    const std::vector<OdometrySample> readings = m.Transition(m.frames[k], static_cast<int>(k));
    log.insert(log.end(), readings.begin() + (log.empty() ? 0 : 1), readings.end());
  }
  if (log.empty()) {
    // One step: the reading at its frame.
    const RobotFrame& f = m.path.frames[m.frames[0] % m.n];
    log.push_back(m.measured[m.frames[0] / m.n][f.odometry_index]);
  }
  return log;
}

}  // namespace semloc::sim
