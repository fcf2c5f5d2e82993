#pragma once

#include <string>
#include <vector>

#include "core/pose2.h"

namespace semloc {

// One odometry reading (a dataset's `odometry.txt`: timestamp v w): the forward speed v
// (m/s, robot frame x) and turn rate w (rad/s, counter-clockwise about z) the robot held over
// the interval that ends at `timestamp` (seconds) and starts at the previous reading's
// timestamp. The first reading of a log marks where the log starts; its v and w are not used.
struct OdometrySample {
  double timestamp = 0.0;  // seconds.
  double v = 0.0;          // m/s.
  double w = 0.0;          // rad/s.
};

// How a robot's odometer reports (scene keys robot.odometry.*, a dataset's meta.json
// "odometry"): readings at rate_hz, each with the noise of seed 000 eq. 5, independent
// zero-mean Gaussian errors dV ~ N(0, sigma_v_mps^2) and dOmega ~ N(0, sigma_w_radps^2) on its v
// and w (sim::MeasureOdometry draws them). Seed 000 gives no values; the defaults are mild (a few
// per cent of walking speed). The errors are per reading, so at fixed sigmas a faster rate
// averages them down: the heading error after time T has standard deviation
// sigma_w_radps * sqrt(T / rate_hz).
struct OdometryModel {
  // Readings per second, > 0. The simulated robot also reads at every frame and at every start
  // and end of a turn (sim/robot.h).
  double rate_hz = 10.0;
  double sigma_v_mps = 0.02;                // >= 0: error of each reading's forward speed.
  double sigma_w_radps = 0.01745329251994;  // 1 deg/s, >= 0: error of each turn rate.
  // Faults (all off by default; the stress suites' odometry transform sets them):
  double slip = 0.0;          // [0, 1): the wheels spin ahead of the body: v * (1 + slip).
  double bias_w_radps = 0.0;  // finite: a constant error added to every turn rate.
  double dropout = 0.0;       // [0, 1): share of readings lost, reporting v = w = 0.
  bool HasFaults() const { return slip != 0.0 || bias_w_radps != 0.0 || dropout != 0.0; }

  // Every violated constraint, one per line ("OdometryModel.rate_hz = 0: must be a finite number
  // > 0 (Hz)"), or "" if valid.
  std::string Validate(const std::string& prefix = "OdometryModel") const;
};

// The differential-drive motion model of seed 000 eq. 5 without its noise terms: drives
// `v * dt` metres along the heading at the middle of the turn `w * dt`. Exact for a straight
// drive (w = 0) and for a turn on the spot (v = 0); a second-order approximation of the arc
// otherwise. Seed 000 writes the translation as (v_t + dV) without dt, i.e. v per step; here
// v is a speed and dt the step's duration, so a log at any rate integrates to the same path.
Pose2 PredictMotion(const Pose2& T_world_robot, double v, double w, double dt);

// Dead reckoning: integrates `samples` with PredictMotion from `start` (the pose at
// samples[0].timestamp). Returns one pose per sample, result[0] == start.
// Throws semloc::InputError if the timestamps are not increasing or a value is not finite.
std::vector<Pose2> DeadReckon(const Pose2& start, const std::vector<OdometrySample>& samples);

}  // namespace semloc
