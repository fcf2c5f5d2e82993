#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "detection/oracle_detector.h"
#include "scenes/scene.h"
#include "stress/suite.h"

namespace semloc::stress {

enum class ParamType { kNumber, kInteger, kPoint, kText };

// One parameter a suite may give a transform.
struct ParamSchema {
  std::string name;
  ParamType type = ParamType::kNumber;
  std::optional<ParamValue> fallback;                     // nullopt: required.
  double min = -std::numeric_limits<double>::infinity();  // numbers and integers.
  double max = std::numeric_limits<double>::infinity();
  std::string unit;                  // "metres", "degrees", "" (named in messages).
  std::vector<std::string> choices;  // text: the values allowed (empty: any name).
};

// A transform a suite can name (docs/stress.md lists them with their parameters).
struct TransformSchema {
  std::string name;
  // True: the world changes and the robot's map stays as it was (mismatch); false: both change.
  bool world_only = false;
  // True: the landmarks of both move (symmetrize, lattice); such a transform must come before any
  // world-only one, so the map gets it too.
  bool moves_landmarks = false;
  std::vector<ParamSchema> params;
};

// Every transform, in the order docs/stress.md describes them.
const std::vector<TransformSchema>& TransformSchemas();
// The schema called `name`, or nullptr.
const TransformSchema* FindTransform(const std::string& name);

// A case's scene after its transforms: the world the frames show, the map the robot knows, and
// the run settings the transforms change.
struct TransformedScene {
  scenes::SceneDescription world;
  scenes::SceneDescription map;
  bool mismatch = false;  // world-only transforms were applied: `map` differs from `world`.
  std::optional<int> kidnap_step;
  int kidnap_jump_frames = 0;
  detection::OracleDetectorOptions oracle;  // the loop's, with the detector faults.
};

// Applies `calls` in order to `scene`; transform t draws from DeriveSeed(seed, kTransform, t).
// Throws InputError naming "<transform>.<parameter>" for values the scene cannot take.
TransformedScene ApplyTransforms(const scenes::SceneDescription& scene,
                                 const std::vector<TransformCall>& calls, std::uint64_t seed);

}  // namespace semloc::stress
