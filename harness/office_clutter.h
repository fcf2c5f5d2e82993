#pragma once

#include <cstdint>
#include <string>

#include "scenes/scene.h"

namespace semloc::harness {

// Seed 002's six object classes, the ones the office clutter scenes place anew.
inline constexpr const char* kSeed002Classes[] = {"mug",   "cup",         "monitor",
                                                  "clock", "door_handle", "ski_boot"};
// Whether `class_name` is one of kSeed002Classes.
bool IsSeed002Class(const std::string& class_name);

// Options of MakeOfficeClutterScene.
struct OfficeClutterOptions {
  std::uint64_t seed = 1;     // with the scene index, seeds every draw (core/random.h).
  int max_mugs_per_desk = 2;  // each desk gets 0..max mugs and 0..max cups; >= 0.
  int max_cups_per_desk = 2;
  double monitor_probability = 0.75;  // per desk, in [0, 1].
  int max_clocks = 2;                 // 1..max wall clocks; >= 1.
  int max_ski_boots = 3;              // 0..max boots on the floor; >= 0.
  int max_look_alikes = 6;            // 0..max jittered mugs and cups that are not landmarks.
  // 0..max bowls, bottles and small boxes on the desks, and small boxes on the floor; colours
  // jittered, not landmarks.
  int max_desk_distractors = 6;
  int max_floor_distractors = 3;
  double scale_jitter = 0.15;  // sizes vary by up to this share, in [0, 0.5).

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// Scene `index` (>= 0) of a generated set of static office clutter scenes (seed 002 sec. 5):
// `office` (the shipped office: its room, door, furniture and distractors) with the six classes
// taken out and placed anew where they belong:
// - mugs, cups and monitors dropped onto the desks' tops (settled by physics: `clutter:`);
// - clocks on the walls, 1.55 to 1.95 m up (within the camera's view from 1-3 m), away from
//   the door and shelves;
// - the door handle on the door leaf, 0.95 to 1.10 m up;
// - ski boots dropped onto free floor by the walls;
// with random yaw, sizes (scale_jitter) and texture variants, plus distractors: look-alike
// mugs and cups with jittered colours, bowls, bottles and small boxes on the desks and boxes on
// the floor. Deterministic in (options.seed, index). The result has
// `clutter:` to settle (sim::SettleClutter, as an Episode does). Throws InputError for invalid
// options, a negative index, or an office without desks, door or the six classes.
scenes::SceneDescription MakeOfficeClutterScene(const scenes::SceneDescription& office, int index,
                                                const OfficeClutterOptions& options = {});

}  // namespace semloc::harness
