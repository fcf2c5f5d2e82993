#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/panorama_camera.h"
#include "localization/grid_localizer.h"
#include "recognition/object_database.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Where a job's object database comes from.
struct FeatureDatabaseSource {
  // A database file (semloc features train); checked against the scene and, if set, extractor.
  std::optional<std::filesystem::path> file;
  // Without a file: the extractor to train with.
  recognition::ExtractorKind extractor = recognition::ExtractorKind::kGrif;
  // Without a file: keep trained databases here, keyed by the resolved scene's text, the
  // camera and the extractor, so a second run does not train again. Empty: no cache.
  std::filesystem::path cache_dir;
  std::function<void(int, int)> progress;  // training views rendered / planned.
};

// The grid localizer's options for recognized bearings: they are good to about half a degree
// and carry ranges, so a residual beyond 3 degrees is taken as a wrong association (measured on
// the office's test path, docs/recognition.md).
localization::GridLocalizerOptions RecognitionGridOptions();

// $SEMLOC_CACHE_DIR, else $XDG_CACHE_HOME/semloc, else ~/.cache/semloc; empty if none is set.
std::filesystem::path DefaultFeatureCacheDir();

// The database `source` names, trained for `scene` and `camera` with the default options when
// there is no file (and no cached copy). Throws InputError if the file is missing, corrupt, of
// another format version or made for another scene or extractor (naming the file).
recognition::ObjectDatabase LoadOrTrainFeatureDatabase(
    const scenes::SceneDescription& scene, const PanoramaCamera& camera,
    const FeatureDatabaseSource& source,
    std::optional<recognition::ExtractorKind> required_extractor = std::nullopt);

}  // namespace semloc::harness
