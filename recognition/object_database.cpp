#include "recognition/object_database.h"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.h"

namespace semloc::recognition {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json PoseToJson(const PartPose& pose) {
  return json::array({pose.x, pose.y, pose.size, pose.orientation});
}

PartPose PoseFromJson(const json& j) {
  return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>(), j.at(3).get<float>()};
}

json ToJson(const ObjectDatabase& db) {
  json cfcms = json::array();
  for (const Cfcm& cfcm : db.cfcms) {
    json parts = json::array();
    for (const ModelPart& part : cfcm.parts) {
      json entry = PoseToJson(part.pose);
      entry.push_back(part.word);
      entry.push_back(part.centre_x);
      entry.push_back(part.centre_y);
      parts.push_back(std::move(entry));
    }
    cfcms.push_back({{"class_id", cfcm.class_id},
                     {"views", cfcm.views},
                     {"centre", {cfcm.centre_x, cfcm.centre_y}},
                     {"horizon", std::isfinite(cfcm.horizon_y) ? json(cfcm.horizon_y) : json()},
                     {"range_m", std::isfinite(cfcm.range_m) ? json(cfcm.range_m) : json()},
                     {"parts", std::move(parts)}});
  }
  const LearningStats& s = db.stats;
  // The library as raw little-endian float32 bytes: a CBOR byte string, 4 bytes a value.
  std::vector<std::uint8_t> library(db.library.size() * sizeof(float));
  std::memcpy(library.data(), db.library.data(), library.size());
  return {{"format", ObjectDatabase::kFormat},
          {"scene", db.scene_name},
          {"extractor", ToString(db.extractor)},
          {"dim", db.dim},
          {"classes", db.class_names},
          {"stats",
           {{"images_before", s.images_before},
            {"images_after", s.images_after},
            {"parts_before", s.parts_before},
            {"parts_after", s.parts_after},
            {"case1", s.case1},
            {"case2", s.case2},
            {"case3", s.case3}}},
          {"library", json::binary(std::move(library))},
          {"cfcms", std::move(cfcms)}};
}

ObjectDatabase FromJson(const json& j) {
  ObjectDatabase db;
  db.scene_name = j.at("scene").get<std::string>();
  db.extractor = ParseExtractorKind(j.at("extractor").get<std::string>(), "extractor");
  db.dim = j.at("dim").get<int>();
  db.class_names = j.at("classes").get<std::vector<std::string>>();
  const json& s = j.at("stats");
  db.stats = {s.at("images_before").get<int>(), s.at("images_after").get<int>(),
              s.at("parts_before").get<int>(),  s.at("parts_after").get<int>(),
              s.at("case1").get<int>(),         s.at("case2").get<int>(),
              s.at("case3").get<int>()};
  const auto& bytes = j.at("library").get_binary();
  if (bytes.size() % sizeof(float) != 0) throw std::runtime_error("library: truncated floats");
  db.library.resize(bytes.size() / sizeof(float));
  std::memcpy(db.library.data(), bytes.data(), bytes.size());
  for (const json& c : j.at("cfcms")) {
    Cfcm cfcm;
    cfcm.class_id = c.at("class_id").get<int>();
    cfcm.views = c.at("views").get<std::vector<int>>();
    cfcm.centre_x = c.at("centre").at(0).get<float>();
    cfcm.centre_y = c.at("centre").at(1).get<float>();
    if (const json& h = c.at("horizon"); !h.is_null()) cfcm.horizon_y = h.get<float>();
    if (const json& r = c.at("range_m"); !r.is_null()) cfcm.range_m = r.get<float>();
    for (const json& p : c.at("parts")) {
      cfcm.parts.push_back(
          {PoseFromJson(p), p.at(4).get<int>(), p.at(5).get<float>(), p.at(6).get<float>()});
    }
    db.cfcms.push_back(std::move(cfcm));
  }
  return db;
}

InputError DatabaseError(const fs::path& path, const std::string& value,
                         const std::string& expected) {
  return InputError(Problem{.file = path.string(), .value = value, .expected = expected});
}

}  // namespace

std::string ObjectDatabase::Validate() const {
  std::string v;
  if (dim <= 0) v += "ObjectDatabase.dim = " + std::to_string(dim) + ": must be > 0\n";
  if (dim > 0 && library.size() % dim != 0) {
    v += "ObjectDatabase.library has " + std::to_string(library.size()) +
         " values: must be a multiple of dim = " + std::to_string(dim) + "\n";
  }
  for (float value : library) {
    if (!std::isfinite(value)) {
      v += "ObjectDatabase.library: must hold finite values\n";
      break;
    }
  }
  const int words = num_words();
  const int classes = static_cast<int>(class_names.size());
  for (size_t c = 0; c < cfcms.size(); ++c) {
    const std::string at = "ObjectDatabase.cfcms[" + std::to_string(c) + "]";
    if (cfcms[c].class_id < 1 || cfcms[c].class_id > classes) {
      v += at + ".class_id = " + std::to_string(cfcms[c].class_id) + ": must be in [1, " +
           std::to_string(classes) + "]\n";
    }
    for (const ModelPart& part : cfcms[c].parts) {
      if (part.word < 0 || part.word >= words) {
        v += at + ".parts: word " + std::to_string(part.word) + " must be in [0, " +
             std::to_string(words) + ")\n";
        break;
      }
      if (!(part.pose.size > 0.0f) || !std::isfinite(part.pose.x) || !std::isfinite(part.pose.y) ||
          !std::isfinite(part.pose.orientation)) {
        v += at + ".parts: poses must be finite with size > 0\n";
        break;
      }
    }
  }
  return v;
}

void WriteObjectDatabase(const ObjectDatabase& database, const fs::path& path) {
  ThrowIfInvalid(database.Validate(), "writing " + path.string());
  const std::vector<std::uint8_t> bytes = json::to_cbor(ToJson(database));
  const fs::path partial = path.string() + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(partial, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, path);
}

ObjectDatabase ReadObjectDatabase(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatabaseError(path, "missing", "an object database (semloc features train)");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const json document = json::from_cbor(bytes, true, false);
  if (document.is_discarded() || !document.is_object()) {
    throw DatabaseError(path, "not CBOR",
                        std::string("a ") + ObjectDatabase::kFormat + " database");
  }
  const std::string format = document.value("format", std::string());
  if (format != ObjectDatabase::kFormat) {
    throw DatabaseError(
        path, "format " + (format.empty() ? std::string("missing") : format),
        std::string(ObjectDatabase::kFormat) + " (re-train with semloc features train)");
  }
  ObjectDatabase database;
  try {
    database = FromJson(document);
  } catch (const std::exception& e) {
    throw DatabaseError(path, "corrupt", std::string("a complete database (") + e.what() + ")");
  }
  const std::string violations = database.Validate();
  if (!violations.empty()) throw DatabaseError(path, "inconsistent", violations);
  return database;
}

void CheckDatabaseFits(const ObjectDatabase& database, const std::string& scene_name,
                       const std::vector<std::string>& class_names,
                       std::optional<ExtractorKind> extractor, const fs::path& path) {
  if (database.scene_name != scene_name || database.class_names != class_names) {
    throw DatabaseError(path, "trained on scene '" + database.scene_name + "'",
                        "a database trained on scene '" + scene_name +
                            "' with its classes (semloc features train)");
  }
  if (extractor && *extractor != database.extractor) {
    throw DatabaseError(path, "extractor " + ToString(database.extractor),
                        "extractor " + ToString(*extractor));
  }
}

}  // namespace semloc::recognition
