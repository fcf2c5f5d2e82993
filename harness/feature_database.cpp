#include "harness/feature_database.h"

#include <cstdlib>
#include <functional>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"
#include "harness/feature_training.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

// The cache file of a scene, camera and extractor: the hash of everything that shapes the
// training views (libstdc++'s std::hash is stable across runs; a collision would only load a
// database that CheckDatabaseFits then refuses or retrains over).
fs::path CacheFile(const fs::path& dir, const scenes::SceneDescription& scene,
                   const PanoramaCamera& camera, recognition::ExtractorKind extractor) {
  std::ostringstream key;
  key << recognition::ObjectDatabase::kFormat << "\n"
      << scenes::SceneToYaml(scene) << "\n"
      << camera.width << "x" << camera.height << " " << ToString(camera.model) << " "
      << camera.min_elevation << " " << camera.max_elevation << "\n"
      << recognition::ToString(extractor);
  std::ostringstream name;
  name << scene.name << "-" << recognition::ToString(extractor) << "-" << std::hex
       << std::hash<std::string>{}(key.str()) << ".db";
  return dir / name.str();
}

}  // namespace

localization::GridLocalizerOptions RecognitionGridOptions() {
  localization::GridLocalizerOptions options;
  options.truncation = DegToRad(3.0);
  return options;
}

fs::path DefaultFeatureCacheDir() {
  if (const char* dir = std::getenv("SEMLOC_CACHE_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return fs::path(xdg) / "semloc";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return fs::path(home) / ".cache" / "semloc";
  }
  return {};
}

recognition::ObjectDatabase LoadOrTrainFeatureDatabase(
    const scenes::SceneDescription& scene, const PanoramaCamera& camera,
    const FeatureDatabaseSource& source,
    std::optional<recognition::ExtractorKind> required_extractor) {
  std::vector<std::string> class_names;
  for (const scenes::LandmarkClass& c : scene.classes) class_names.push_back(c.name);
  if (source.file) {
    recognition::ObjectDatabase db = recognition::ReadObjectDatabase(*source.file);
    recognition::CheckDatabaseFits(db, scene.name, class_names, required_extractor, *source.file);
    return db;
  }
  fs::path cached;
  if (!source.cache_dir.empty()) {
    cached = CacheFile(source.cache_dir, scene, camera, source.extractor);
    if (fs::exists(cached)) {
      try {
        recognition::ObjectDatabase db = recognition::ReadObjectDatabase(cached);
        recognition::CheckDatabaseFits(db, scene.name, class_names, source.extractor, cached);
        return db;
      } catch (const InputError&) {
        // A stale or damaged cache entry is trained over.
      }
    }
  }
  FeatureTrainingOptions options;
  options.extractor = source.extractor;
  options.progress = source.progress;
  recognition::ObjectDatabase db = TrainFeatureDatabase(scene, camera, options).database;
  if (!cached.empty()) {
    std::error_code error;
    fs::create_directories(cached.parent_path(), error);
    if (!error) recognition::WriteObjectDatabase(db, cached);
  }
  return db;
}

}  // namespace semloc::harness
