#pragma once

#include <string>

namespace semloc {

// Laser sensor models: geometry, timing and noise of the scanners sim::LaserScanner simulates.
// Like PanoramaCamera they are plain values, read from a scene's `sensors:` section and recorded
// with datasets. Angles in radians, lengths in metres, times in seconds; bearings as in
// docs/design.md (robot frame, counter-clockwise from x_R); elevation positive up.

// Per-beam noise. All draws come from the caller's generator (sim::LaserScanner::Scan).
struct LaserNoise {
  double range_sigma_m = 0.0;          // std of Gaussian noise added to every return, metres.
  double dropout_probability = 0.0;    // probability a beam that hit something returns nothing.
  double max_range_probability = 0.0;  // probability a beam that hit reports max_range instead.
  // Std of the pointing error, radians: the beam actually cast is turned by independent
  // Gaussian azimuth and elevation offsets, while the scan reports the nominal direction.
  double angular_jitter_sigma = 0.0;
  // Beams without a return (no surface in range, dropout) report range = max_range (as many
  // real drivers do) instead of +inf.
  bool no_return_as_max_range = false;

  bool IsZero() const;
  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// Range limits shared by every model.
struct LaserRangeLimits {
  double min_range_m = 0.05;  // surfaces closer than this are not seen; >= 0.
  double max_range_m = 30.0;  // > min_range_m.
};

// A planar scanner (Hokuyo / SICK style) at mount_height above the floor, beams in the robot's
// horizontal plane. Beam i looks at bearing -fov/2 + i * angular_resolution (right to left, as
// ROS LaserScan) for i in [0, NumBeams()); a full circle (fov = 2 pi) does not repeat its first
// beam. Beams are fired in order over one rotation of 1 / scan_rate_hz.
struct PlanarLaserModel {
  double fov = 4.71238898038469;                     // radians; 270 deg; in (0, 2 pi].
  double angular_resolution = 0.004363323129985824;  // radians; 0.25 deg; > 0.
  double mount_height_m = 0.3;                       // metres above the floor.
  double scan_rate_hz = 40.0;                        // rotations per second; > 0.
  LaserRangeLimits range;
  LaserNoise noise;

  int NumBeams() const;
  double BeamBearing(int beam) const;
  double BeamTime(int beam) const;  // seconds from the scan start.
  double ScanDuration() const;      // seconds from the first to just after the last beam.
  std::string Validate() const;
};

// A spinning multi-beam scanner (Velodyne / Ouster style): `beams` lasers at elevations spread
// evenly from max_elevation (row 0) to min_elevation (last row), turning clockwise seen from
// above. Column c fires at bearing pi - 2 pi (c + 0.5) / columns, the panorama's column
// convention (docs/design.md), at time c / (columns * rotation_rate_hz).
struct SpinningLaserModel {
  int beams = 64;                              // > 0.
  double min_elevation = -0.4345968657;        // radians; -24.9 deg (HDL-64E).
  double max_elevation = 0.03490658503988659;  // radians; +2 deg.
  int columns = 1024;                          // firings per revolution; > 0.
  double mount_height_m = 1.9;                 // metres above the floor.
  double rotation_rate_hz = 10.0;              // > 0.
  LaserRangeLimits range = {.min_range_m = 0.3, .max_range_m = 100.0};
  LaserNoise noise;

  double BeamElevation(int row) const;
  double ColumnBearing(int column) const;
  double ColumnTime(int column) const;
  double ScanDuration() const;
  std::string Validate() const;
};

// The tilting/panning laser of seed 002: a line scanner whose scan plane is vertical, on a pan
// unit turning it from pan_min to pan_max (bearings in the robot frame) at pan_rate while the
// scanner sweeps line_rate scanlines per second. Each scanline has beams every
// vertical_resolution from max_elevation (row 0) down to min_elevation; beam j of line i is
// fired at t = (i + j / beams_per_line) / line_rate_hz and points at the pan angle of that
// instant, so lines are slightly slanted as on the real unit. The pan axis is vertical through
// the robot origin; the laser sits on it at mount_height.
struct TiltingLaserModel {
  double vertical_resolution = 0.008726646259971648;  // radians; 0.5 deg (seed 002).
  double line_rate_hz = 75.0;                         // scanlines per second (seed 002).
  double pan_rate = 0.6544984694978736;               // radians/s; 37.5 deg/s (seed 002).
  // Pan limits and elevations: seed 002 is silent; +-30 deg covers its camera's view.
  double pan_min = -0.5235987755982988;        // radians; -30 deg.
  double pan_max = 0.5235987755982988;         // radians; +30 deg.
  double min_elevation = -0.6981317007977318;  // radians; -40 deg.
  double max_elevation = 0.3490658503988659;   // radians; +20 deg.
  double mount_height_m = 1.2;                 // metres above the floor.
  LaserRangeLimits range = {.min_range_m = 0.1, .max_range_m = 30.0};
  LaserNoise noise;

  int BeamsPerLine() const;
  int NumLines() const;  // lines fitted into [pan_min, pan_max] at pan_rate / line_rate_hz apart.
  double BeamElevation(int row) const;
  double BeamTime(int line, int row) const;
  double PanAt(double time) const;  // bearing of the scan plane at `time` seconds.
  double ScanDuration() const;
  std::string Validate() const;
};

}  // namespace semloc
