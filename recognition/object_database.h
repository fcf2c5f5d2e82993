#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "recognition/local_features.h"

namespace semloc::recognition {

// One part of a common-frame constellation model (seed 001 sec. 4.1, Fig. 5): its pose in the
// model's frame (the pixels of the training view the model was started from) and the index of
// the appearance library entry it looks like.
struct ModelPart {
  PartPose pose;
  int word = -1;  // index into ObjectDatabase::library, >= 0.
  // The object's centre in the model frame as the training views that showed this part placed
  // it (their mean): parts seen from one side vote for that side's centre, so a recognition
  // from between merged viewpoints gets the centre of the views it resembles.
  float centre_x = 0.0f;
  float centre_y = 0.0f;
};

// A view-tuned CFCM: one object class seen from a cluster of similar viewpoints (views whose
// parts map onto each other by a similarity transform, sec. 4.2 Case 3).
struct Cfcm {
  int class_id = 0;        // 1-based, as in the scene's ObjectMap.
  std::vector<int> views;  // training views merged into it (TrainingView::view_id).
  float centre_x = 0.0f;   // the object's centre in the model frame, pixels.
  float centre_y = 0.0f;
  // The camera's horizon row in the model frame (mean over the merged views), NaN if unknown.
  // An upright camera on a flat floor keeps it on the panorama's horizon row (Recognizer).
  float horizon_y = std::numeric_limits<float>::quiet_NaN();
  // The horizontal range (metres) at which the object shows at the model frame's scale: apparent
  // size goes as 1 / range, so a recognition at scale s is range_m / s away. NaN if unknown.
  float range_m = std::numeric_limits<float>::quiet_NaN();
  std::vector<ModelPart> parts;
};

// Counts behind seed 001 Table 2.
struct LearningStats {
  int images_before = 0;  // training views.
  int images_after = 0;   // CFCMs.
  int parts_before = 0;   // parts extracted from the training views.
  int parts_after = 0;    // appearance library entries after k-means.
  int case1 = 0;          // views that started a CFCM with new library entries.
  int case2 = 0;          // views that started a CFCM sharing entries with another.
  int case3 = 0;          // views merged into an existing CFCM.
};

// A learned object database: the shared appearance library and the CFCMs, plus what it was made
// for, so a database is never used with another scene or extractor.
struct ObjectDatabase {
  static constexpr const char* kFormat = "semloc-features/2";

  std::string scene_name;  // SceneDescription::name it was trained on.
  ExtractorKind extractor = ExtractorKind::kGrif;
  int dim = 0;                           // descriptor length.
  std::vector<std::string> class_names;  // class id k is class_names[k - 1].
  std::vector<float> library;            // num_words() x dim, row-major, rows unit length.
  std::vector<Cfcm> cfcms;
  LearningStats stats;

  int num_words() const { return dim > 0 ? static_cast<int>(library.size()) / dim : 0; }
  // Every violated invariant (sizes, word indices, class ids), one per line, or "".
  std::string Validate() const;
};

// Writes `database` to `path` (a CBOR document, docs/recognition.md), replacing it atomically.
// Throws std::runtime_error if the file cannot be written.
void WriteObjectDatabase(const ObjectDatabase& database, const std::filesystem::path& path);

// Reads a database written by WriteObjectDatabase. Throws InputError naming the file if it is
// missing, not a semloc-features/2 database, corrupt or inconsistent.
ObjectDatabase ReadObjectDatabase(const std::filesystem::path& path);

// Throws InputError naming `path` unless `database` was made for a scene called `scene_name`
// with these classes (and, if given, with `extractor`); `path` only labels the message.
void CheckDatabaseFits(const ObjectDatabase& database, const std::string& scene_name,
                       const std::vector<std::string>& class_names,
                       std::optional<ExtractorKind> extractor, const std::filesystem::path& path);

}  // namespace semloc::recognition
