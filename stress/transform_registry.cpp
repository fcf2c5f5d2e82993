#include "stress/transform_registry.h"

#include <stdexcept>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "stress/transforms.h"

namespace semloc::stress {
namespace {

ParamSchema Number(const std::string& name, std::optional<double> fallback, double min, double max,
                   const std::string& unit = "") {
  ParamSchema p{.name = name, .type = ParamType::kNumber, .min = min, .max = max, .unit = unit};
  if (fallback) p.fallback = ParamValue{.numbers = {*fallback}};
  return p;
}

ParamSchema Integer(const std::string& name, std::optional<int> fallback, int min, int max) {
  ParamSchema p{.name = name, .type = ParamType::kInteger, .min = double(min), .max = double(max)};
  if (fallback) p.fallback = ParamValue{.numbers = {double(*fallback)}};
  return p;
}

ParamSchema Point(const std::string& name, std::optional<Eigen::Vector2d> fallback) {
  ParamSchema p{.name = name, .type = ParamType::kPoint, .unit = "metres"};
  if (fallback) p.fallback = ParamValue{.numbers = {fallback->x(), fallback->y()}};
  return p;
}

ParamSchema Text(const std::string& name) { return {.name = name, .type = ParamType::kText}; }
ParamSchema Choice(const std::string& name, const std::string& fallback,
                   std::vector<std::string> choices) {
  return {.name = name,
          .type = ParamType::kText,
          .fallback = ParamValue{.text = fallback},
          .choices = std::move(choices)};
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxCount = 100000;

int Int(const TransformCall& call, const std::string& name) {
  return static_cast<int>(call.Get(name).numbers.at(0));
}
double Num(const TransformCall& call, const std::string& name) {
  return call.Get(name).numbers.at(0);
}
Eigen::Vector2d Pt(const TransformCall& call, const std::string& name) {
  const std::vector<double>& n = call.Get(name).numbers;
  return {n.at(0), n.at(1)};
}

}  // namespace

const std::vector<TransformSchema>& TransformSchemas() {
  static const std::vector<TransformSchema> kSchemas = {
      {"symmetrize",
       false,
       true,
       {Point("centre", std::nullopt), Choice("what", "landmarks", {"landmarks", "all"})}},
      {"lattice",
       false,
       true,
       {Text("class"), Integer("rows", 3, 1, 1000), Integer("cols", 3, 1, 1000),
        Point("spacing_m", Eigen::Vector2d(4.0, 4.0)), Point("centre", std::nullopt),
        Number("z_m", 0.0, -kInf, kInf, "metres")}},
      {"look_alikes",
       false,
       false,
       {Text("class"), Integer("count", std::nullopt, 0, kMaxCount),
        Number("near_path_m", 4.0, 2.0, kInf, "metres"), Number("color_jitter", 0.1, 0.0, 1.0)}},
      {"crowd",
       false,
       false,
       {Integer("count", std::nullopt, 0, kMaxCount),
        Number("near_path_m", 3.0, 2.0, kInf, "metres")}},
      {"lighting",
       false,
       false,
       {Number("variation", 0.0, 0.0, 0.99), Integer("cycles", 2, 1, 64),
        Number("exposure_ev", 0.0, -8.0, 8.0)}},
      {"move_landmarks",
       true,
       false,
       {Integer("count", std::nullopt, 0, kMaxCount),
        Number("distance_m", 2.0, 0.0, kInf, "metres")}},
      {"remove_landmarks", true, false, {Integer("count", std::nullopt, 0, kMaxCount)}},
      {"swap_landmarks", true, false, {Integer("count", std::nullopt, 0, kMaxCount)}},
      {"add_objects",
       true,
       false,
       {Integer("count", std::nullopt, 0, kMaxCount),
        Number("near_path_m", 4.0, 2.0, kInf, "metres")}},
      {"odometry",
       false,
       false,
       {Number("slip", 0.0, 0.0, 0.95), Number("bias_w_deg", 0.0, -90.0, 90.0, "degrees/s"),
        Number("dropout", 0.0, 0.0, 0.95)}},
      {"detector_faults",
       false,
       false,
       {Number("miss", 0.05, 0.0, 1.0), Number("hallucinations", 0.0, 0.0, 100.0),
        Number("confusion", 0.0, 0.0, 1.0)}},
      {"kidnap",
       false,
       false,
       {Integer("step", std::nullopt, 2, kMaxCount), Integer("jump_frames", 0, 0, kMaxCount)}},
  };
  return kSchemas;
}

const TransformSchema* FindTransform(const std::string& name) {
  for (const TransformSchema& s : TransformSchemas()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const ParamValue& TransformCall::Get(const std::string& param) const {
  for (const auto& [name, value] : params) {
    if (name == param) return value;
  }
  throw std::logic_error("transform " + name + " has no parameter " + param);
}

TransformedScene ApplyTransforms(const scenes::SceneDescription& scene,
                                 const std::vector<TransformCall>& calls, std::uint64_t seed) {
  TransformedScene out{.world = scene, .map = scene};
  for (size_t t = 0; t < calls.size(); ++t) {
    const TransformCall& c = calls[t];
    const std::uint64_t s = DeriveSeed(seed, streams::kTransform, t);
    const TransformSchema* schema = FindTransform(c.name);
    if (schema == nullptr) throw std::logic_error("unknown transform " + c.name);
    scenes::SceneDescription& w = out.world;
    if (c.name == "symmetrize") {
      const std::string& what = c.Get("what").text;  // checked by the suite parser.
      w = Symmetrize(
          w, Pt(c, "centre"),
          what == "all" ? SymmetrizeWhat::kLandmarksAndDistractors : SymmetrizeWhat::kLandmarks);
    } else if (c.name == "lattice") {
      w = Lattice(w, LatticeSpec{.class_name = c.Get("class").text,
                                 .rows = Int(c, "rows"),
                                 .cols = Int(c, "cols"),
                                 .spacing_m = Pt(c, "spacing_m"),
                                 .centre = Pt(c, "centre"),
                                 .z_m = Num(c, "z_m")});
    } else if (c.name == "look_alikes") {
      w = LookAlikes(w, c.Get("class").text, Int(c, "count"), Num(c, "near_path_m"),
                     Num(c, "color_jitter"), s);
    } else if (c.name == "crowd") {
      w = Crowd(w, Int(c, "count"), Num(c, "near_path_m"), s);
    } else if (c.name == "lighting") {
      w.degradations.lighting_variation = Num(c, "variation");
      w.degradations.lighting_cycles = Int(c, "cycles");
      w.degradations.exposure_ev = Num(c, "exposure_ev");
    } else if (c.name == "move_landmarks") {
      w = MoveLandmarks(w, Int(c, "count"), Num(c, "distance_m"), s);
    } else if (c.name == "remove_landmarks") {
      w = RemoveLandmarks(w, Int(c, "count"), s);
    } else if (c.name == "swap_landmarks") {
      w = SwapLandmarks(w, Int(c, "count"), s);
    } else if (c.name == "add_objects") {
      w = AddObjects(w, Int(c, "count"), Num(c, "near_path_m"), s);
    } else if (c.name == "odometry") {
      w.robot.odometry.slip = Num(c, "slip");
      w.robot.odometry.bias_w_radps = DegToRad(Num(c, "bias_w_deg"));
      w.robot.odometry.dropout = Num(c, "dropout");
    } else if (c.name == "detector_faults") {
      out.oracle.miss_base = Num(c, "miss");
      out.oracle.hallucinations_per_frame = Num(c, "hallucinations");
      out.oracle.confusion_probability = Num(c, "confusion");
    } else if (c.name == "kidnap") {
      out.kidnap_step = Int(c, "step");
      out.kidnap_jump_frames = Int(c, "jump_frames");
    }
    // A transform of both keeps the map in step; a world-only one leaves it behind.
    if (schema->world_only) {
      out.mismatch = true;
    } else if (!out.mismatch) {
      out.map = w;
    } else if (schema->moves_landmarks) {
      throw InputError(Problem{.key = c.name,
                               .expected =
                                   "expected transforms that change the map's landmarks listed "
                                   "before the world-only ones"});
    }
  }
  return out;
}

}  // namespace semloc::stress
