#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <random>
#include <sstream>

#include "apps/cli.h"
#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "harness/closed_loop.h"
#include "harness/floor_plan_builder.h"
#include "harness/templates.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace semloc::python {

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Rgb8Array = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// Seed 000's soft detector for a simulator's scene and map (semloc.SoftDetector), conditioned
// as the closed loop conditions it for the particle filter.
struct SoftDetectorHandle {
  std::unique_ptr<detection::Detector> detector;
  PanoramaCamera camera;
  std::vector<std::string> class_names;
};

// The closed loop's particle filter on a simulator's map and floor plan (semloc.ParticleFilter).
struct ParticleFilterHandle {
  std::unique_ptr<localization::ParticleFilter> filter;
};

SoftDetectorHandle MakeSoftDetector(const SimulatorHandle& s, const py::object& width,
                                    const py::object& height) {
  const harness::SceneFile& file = *s.scene.file;
  SoftDetectorHandle handle;
  handle.camera = CameraWith(file.scene, width, height, py::none());
  py::gil_scoped_release release;
  harness::ClosedLoopOptions options;
  options.detectors = {harness::DetectorKind::kSoft};
  options.detector_settings = file.detector_settings;
  options.templates = harness::CutTemplates(file.scene, handle.camera, file.detector_settings.cut);
  const ObjectMap& map = s.simulator->object_map();
  std::vector<harness::LoopDetector> detectors =
      harness::MakeLoopDetectors(options, map, handle.camera, file.scene.robot.camera_height_m);
  handle.detector = std::move(detectors.front().detector);
  handle.class_names = map.class_names;
  return handle;
}

py::dict Detect(SoftDetectorHandle& d, const Rgb8Array& rgb) {
  Frame frame;
  frame.panorama.camera = d.camera;
  frame.panorama.rgb = ArrayToImage<std::uint8_t>(rgb, 3, "rgb");
  detection::Observation observation;
  {
    py::gil_scoped_release release;
    observation = d.detector->Detect(frame);
  }
  py::dict heatmaps;
  for (BearingHeatmap& h : observation.heatmaps) {
    heatmaps[py::str(d.class_names.at(h.class_id - 1))] =
        py::array_t<double>(static_cast<py::ssize_t>(h.values.size()), h.values.data());
  }
  return heatmaps;
}

ParticleFilterHandle MakeParticleFilter(const SimulatorHandle& s, long long particles,
                                        std::uint64_t seed, std::optional<double> gain) {
  if (particles <= 0 || particles > localization::kMaxParticles) {
    throw InputError(Problem{.key = "particles",
                             .value = std::to_string(particles),
                             .expected = "expected a particle count in [1, " +
                                         std::to_string(localization::kMaxParticles) + "]"});
  }
  py::gil_scoped_release release;
  localization::ParticleFilterOptions options = harness::DefaultLoopFilterOptions();
  options.num_particles = static_cast<int>(particles);
  if (gain) options.likelihood.gain = *gain;
  ThrowIfInvalid(options.Validate());
  const harness::ClosedLoopOptions loop;
  return ParticleFilterHandle{std::make_unique<localization::ParticleFilter>(
      options, s.simulator->object_map(), std::mt19937_64(DeriveSeed(seed, streams::kLocalizer, 0)),
      harness::BuildFloorPlan(s.scene.file->scene, loop.floor_plan))};
}

std::vector<BearingHeatmap> HeatmapsFromPython(const localization::ParticleFilter& filter,
                                               const py::dict& heatmaps) {
  std::vector<BearingHeatmap> out;
  for (const auto& [key, value] : heatmaps) {
    const std::string name = py::str(key);
    const std::optional<int> class_id = filter.map().ClassId(name);
    if (!class_id) {
      std::string known;
      for (const std::string& c : filter.map().class_names) {
        if (!known.empty()) known += ", ";
        known += c;
      }
      throw InputError(Problem{.key = "heatmaps",
                               .value = name,
                               .expected = "expected a class of the map (" + known + ")"});
    }
    const DoubleArray values = py::cast<DoubleArray>(value);
    if (values.ndim() != 1) {
      throw InputError(Problem{.key = "heatmaps['" + name + "']",
                               .value = std::to_string(values.ndim()) + " dimensions",
                               .expected = "expected one value per bearing bin (1 dimension)"});
    }
    BearingHeatmap h(*class_id, static_cast<int>(values.shape(0)));
    std::copy(values.data(), values.data() + values.shape(0), h.values.begin());
    out.push_back(std::move(h));
  }
  return out;
}

py::dict SummaryToPython(const localization::ParticleFilterSummary& s) {
  py::dict d;
  d["estimate"] = PoseToPython(s.estimate);
  py::list modes;
  for (const localization::PoseMode& mode : s.modes) {
    py::dict m;
    m["pose"] = PoseToPython(mode.pose);
    m["mass"] = mode.mass;
    m["num_particles"] = mode.num_particles;
    modes.append(std::move(m));
  }
  d["modes"] = modes;
  d["effective_sample_size"] = s.effective_sample_size;
  d["resampled"] = s.resampled;
  d["num_particles"] = s.num_particles;
  return d;
}

py::array ParticlesToPython(const localization::ParticleFilter& filter) {
  const std::vector<Pose2> poses = filter.Poses();
  py::array_t<double> array({static_cast<py::ssize_t>(poses.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (size_t i = 0; i < poses.size(); ++i) {
    out(i, 0) = poses[i].x;
    out(i, 1) = poses[i].y;
    out(i, 2) = RadToDeg(poses[i].yaw);
  }
  return array;
}

py::tuple Cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"semloc"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  int status = 0;
  {
    py::gil_scoped_release release;
    status = cli::Run(static_cast<int>(argv.size()), argv.data(), out, err);
  }
  return py::make_tuple(status, out.str(), err.str());
}

}  // namespace

void BindLoop(py::module_& m) {
  py::class_<SoftDetectorHandle>(m, "SoftDetector",
                                 "Seed 000's soft detector with the scene's templates and "
                                 "settings, as the closed loop runs it.")
      .def(py::init(&MakeSoftDetector), py::arg("simulator"), py::kw_only(),
           py::arg("width") = py::none(), py::arg("height") = py::none(),
           "Cuts the templates from the simulator's scene for its panorama camera (WIDTH x "
           "HEIGHT when given).")
      .def("detect", &Detect, py::arg("rgb"),
           "Heatmaps of an H x W x 3 uint8 panorama of the detector's size: class name -> "
           "float64 array of bearing bins in [0, 1] (bin i centred at -180 + 360 (i + 0.5) / N "
           "degrees), conditioned for the particle filter.")
      .def_property_readonly("classes", [](const SoftDetectorHandle& d) { return d.class_names; });

  py::class_<ParticleFilterHandle>(m, "ParticleFilter",
                                   "Seed 000's particle filter with the closed loop's options, "
                                   "in the simulator's map and floor plan.")
      .def(py::init(&MakeParticleFilter), py::arg("simulator"), py::kw_only(),
           py::arg("particles") = 2000, py::arg("seed") = 1, py::arg("gain") = py::none(),
           "PARTICLES uniform over the free floor, drawn from SEED as `semloc run --seed` "
           "draws them; GAIN the likelihood gain (the loop gives the soft detector 0.5).")
      .def(
          "predict",
          [](ParticleFilterHandle& p, double v, double w, double dt) {
            p.filter->Predict(v, w, dt);
          },
          py::arg("v"), py::arg("w"), py::arg("dt"),
          "Motion update: speed V (m/s) and turn rate W (rad/s) held for DT seconds.")
      .def(
          "predict_odometry",
          [](ParticleFilterHandle& p, const DoubleArray& odometry) {
            p.filter->PredictOdometry(OdometryFromArray(odometry, "odometry"));
          },
          py::arg("odometry"), "Motion update from a frame's odometry array (N x 3).")
      .def(
          "update",
          [](ParticleFilterHandle& p, const py::dict& heatmaps) {
            const std::vector<BearingHeatmap> h = HeatmapsFromPython(*p.filter, heatmaps);
            localization::ParticleFilterSummary summary;
            {
              py::gil_scoped_release release;
              summary = p.filter->Update(h);
            }
            return SummaryToPython(summary);
          },
          py::arg("heatmaps"),
          "Perception update from class name -> heatmap (SoftDetector.detect's output): a dict "
          "of estimate (x, y, yaw_deg), modes, effective_sample_size, resampled, "
          "num_particles.")
      .def(
          "initialize_gaussian",
          [](ParticleFilterHandle& p, const py::object& pose, double sigma_xy_m,
             double sigma_yaw_deg) {
            p.filter->InitializeGaussian(PoseFromPython(pose, "pose"), sigma_xy_m,
                                         DegToRad(sigma_yaw_deg));
          },
          py::arg("pose"), py::arg("sigma_xy_m"), py::arg("sigma_yaw_deg"))
      .def("initialize_uniform", [](ParticleFilterHandle& p) { p.filter->InitializeUniform(); })
      .def_property_readonly(
          "particles", [](const ParticleFilterHandle& p) { return ParticlesToPython(*p.filter); },
          "N x 3 (x, y, yaw_deg).")
      .def_property_readonly("weights",
                             [](const ParticleFilterHandle& p) {
                               const std::vector<double> w = p.filter->Weights();
                               return py::array_t<double>(static_cast<py::ssize_t>(w.size()),
                                                          w.data());
                             })
      .def_property_readonly("estimate", [](const ParticleFilterHandle& p) {
        return PoseToPython(p.filter->Summarize().estimate);
      });

  m.def("cli", &Cli, py::arg("args"),
        "Runs the command line in this process: cli(['validate', 'scenes/station.yaml']) -> "
        "(exit status, stdout, stderr).");
}

}  // namespace semloc::python
