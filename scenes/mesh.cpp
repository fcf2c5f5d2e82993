#include "scenes/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "scenes/internal/mesh_checks.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;

InputError MeshError(const fs::path& path, const std::string& what) {
  return InputError(Problem{.file = path.string(), .expected = what});
}

std::shared_ptr<const ImageRgb8> ToRgb(const cv::Mat& decoded) {
  if (decoded.empty()) return nullptr;
  cv::Mat rgb;
  switch (decoded.channels()) {
    case 1:
      cv::cvtColor(decoded, rgb, cv::COLOR_GRAY2RGB);
      break;
    case 3:
      cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB);
      break;
    case 4:
      cv::cvtColor(decoded, rgb, cv::COLOR_BGRA2RGB);
      break;
    default:
      return nullptr;
  }
  if (rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U, rgb.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  return std::make_shared<ImageRgb8>(cv_bridge::FromMat<std::uint8_t>(rgb));
}

// Textures shared between the materials of one file, keyed by the name the file uses.
class TextureLoader {
 public:
  TextureLoader(const aiScene& scene, fs::path folder, std::vector<std::string>* missing)
      : scene_(scene), folder_(std::move(folder)), missing_(missing) {}

  std::shared_ptr<const ImageRgb8> Load(const std::string& name, fs::path* resolved) {
    if (auto it = cache_.find(name); it != cache_.end()) {
      *resolved = it->second.second;
      return it->second.first;
    }
    std::shared_ptr<const ImageRgb8> image;
    fs::path path;
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(name.c_str())) {
      image = DecodeEmbedded(*embedded);
    } else {
      std::string relative = name;
      std::replace(relative.begin(), relative.end(), '\\', '/');
      path = fs::path(relative).is_absolute() ? fs::path(relative) : folder_ / relative;
      std::error_code ec;
      if (fs::is_regular_file(path, ec)) image = ToRgb(cv::imread(path.string(), cv::IMREAD_COLOR));
    }
    if (!image) {
      missing_->push_back("texture " + (path.empty() ? name : path.string()) +
                          " not found or unreadable; its material uses the diffuse colour");
    }
    cache_[name] = {image, path};
    *resolved = path;
    return image;
  }

 private:
  static std::shared_ptr<const ImageRgb8> DecodeEmbedded(const aiTexture& texture) {
    if (texture.mHeight == 0) {  // Compressed (PNG, JPEG, ...): mWidth is the byte count.
      const auto* bytes = reinterpret_cast<const uchar*>(texture.pcData);
      const std::vector<uchar> buffer(bytes, bytes + texture.mWidth);
      return ToRgb(cv::imdecode(buffer, cv::IMREAD_COLOR));
    }
    auto image = std::make_shared<ImageRgb8>(texture.mWidth, texture.mHeight, 3);
    for (unsigned v = 0; v < texture.mHeight; ++v) {
      for (unsigned u = 0; u < texture.mWidth; ++u) {
        const aiTexel& t = texture.pcData[v * texture.mWidth + u];
        image->at(u, v, 0) = t.r;
        image->at(u, v, 1) = t.g;
        image->at(u, v, 2) = t.b;
      }
    }
    return image;
  }

  const aiScene& scene_;
  fs::path folder_;
  std::vector<std::string>* missing_;
  std::map<std::string, std::pair<std::shared_ptr<const ImageRgb8>, fs::path>> cache_;
};

// Collects what assimp logs at error severity during one import. Assimp recovers from many
// malformations (an empty face, a missing material) and reports them only to its logger; a
// simulator must not silently draw a repaired mesh, so these become errors (or warnings, see
// IsRecoverable). Assimp's logger is process-wide, hence the mutex around every import.
class ImportLog : public Assimp::LogStream {
 public:
  ImportLog() {
    if (!Assimp::DefaultLogger::isNullLogger())
      owned_logger_ = false;
    else
      Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
    Assimp::DefaultLogger::get()->attachStream(this, Assimp::Logger::Err);
  }
  ~ImportLog() override {
    Assimp::DefaultLogger::get()->detachStream(this, Assimp::Logger::Err);
    if (owned_logger_) Assimp::DefaultLogger::kill();
  }
  void write(const char* message) override {
    std::string text(message);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    // Assimp prefixes "Error, T0: ".
    if (const auto colon = text.find(": "); colon != std::string::npos && colon < 16) {
      text = text.substr(colon + 2);
    }
    messages_.push_back(text);
  }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  bool owned_logger_ = true;
  std::vector<std::string> messages_;
};

// A material referenced without a definition gets assimp's default material: the geometry is
// intact, so that is a warning. Everything else assimp logs as an error means lost geometry.
bool IsRecoverable(const std::string& message) {
  return message.find("failed to locate material") != std::string::npos;
}

std::mutex& ImportMutex() {
  static std::mutex mutex;
  return mutex;
}

Material ConvertMaterial(const aiMaterial& source, TextureLoader& textures) {
  Material material;
  aiString name;
  if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
  aiColor4D colour;
  if (source.Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS ||
      source.Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS) {
    material.diffuse_rgb = {colour.r, colour.g, colour.b};
  }
  aiColor3D emissive;
  if (source.Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == AI_SUCCESS) {
    material.emissive_rgb = {emissive.r, emissive.g, emissive.b};
  }
  material.diffuse_rgb = material.diffuse_rgb.cwiseMax(0.0f).cwiseMin(1.0f);
  material.emissive_rgb = material.emissive_rgb.cwiseMax(0.0f).cwiseMin(1.0f);
  aiString texture;
  if (source.GetTexture(aiTextureType_BASE_COLOR, 0, &texture) == AI_SUCCESS ||
      source.GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS) {
    material.diffuse_texture = textures.Load(texture.C_Str(), &material.texture_path);
    // A texture modulates the diffuse colour; files often leave Kd at 0 or 1 arbitrarily,
    // so a textured material shows the texture as it is.
    if (material.diffuse_texture) material.diffuse_rgb = Eigen::Vector3f::Ones();
  }
  return material;
}

// Rotation taking the mesh's up axis to world z: +90 deg about x maps y to z.
Eigen::Matrix3f UpRotation(UpAxis up) {
  if (up == UpAxis::kZ) return Eigen::Matrix3f::Identity();
  return Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX())
      .toRotationMatrix();
}

}  // namespace

std::size_t MeshAsset::NumTriangles() const {
  std::size_t n = 0;
  for (const MeshPart& part : parts) n += part.indices.size() / 3;
  return n;
}

MeshAsset LoadMeshAsset(const MeshRef& mesh) {
  const fs::path& path = mesh.path;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw MeshError(path, "mesh file not found");
  if (!fs::is_regular_file(path, ec)) throw MeshError(path, "mesh path is not a regular file");
  if (!(mesh.scale > 0.0) || !std::isfinite(mesh.scale)) {
    throw MeshError(path, "mesh scale " + std::to_string(mesh.scale) + " must be finite and > 0");
  }

  if (auto problem = internal::CheckMeshFile(path)) throw InputError(std::move(*problem));

  const std::lock_guard<std::mutex> lock(ImportMutex());
  ImportLog log;
  Assimp::Importer importer;
  // Points and lines are of no use to a renderer or a collision world: drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure |
                         aiProcess_SortByPType | aiProcess_PreTransformVertices |
                         aiProcess_FindDegenerates | aiProcess_FindInvalidData;
  // Read first, post-process second: errors the reader logs mean the file is broken, while
  // what post-processing logs (FindInvalidData dropping a constant UV channel, say) is repair
  // of a valid file and only worth a warning.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    throw MeshError(path,
                    std::string("assimp cannot import the mesh: ") + importer.GetErrorString());
  }
  MeshAsset asset;
  asset.path = path;
  for (const std::string& message : log.messages()) {
    if (!IsRecoverable(message)) throw MeshError(path, "malformed mesh: " + message);
    asset.warnings.push_back(message);
  }
  const std::size_t read_messages = log.messages().size();
  scene = importer.ApplyPostProcessing(flags);
  if (scene == nullptr) {
    throw MeshError(path,
                    std::string("assimp cannot import the mesh: ") + importer.GetErrorString());
  }
  for (std::size_t i = read_messages; i < log.messages().size(); ++i) {
    asset.warnings.push_back(log.messages()[i]);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mNumMeshes == 0) {
    throw MeshError(path, "mesh file has no triangles");
  }

  TextureLoader textures(*scene, path.parent_path(), &asset.warnings);
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    asset.materials.push_back(ConvertMaterial(*scene->mMaterials[m], textures));
  }
  if (asset.materials.empty()) asset.materials.emplace_back();

  const Eigen::Matrix3f rotation = UpRotation(mesh.up);
  const float scale = static_cast<float>(mesh.scale);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& source = *scene->mMeshes[i];
    if ((source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || source.mNumVertices == 0) {
      continue;
    }
    MeshPart part;
    part.material = std::min<int>(source.mMaterialIndex, asset.materials.size() - 1);
    part.positions.reserve(source.mNumVertices);
    for (unsigned v = 0; v < source.mNumVertices; ++v) {
      const aiVector3D& p = source.mVertices[v];
      const Eigen::Vector3f position = scale * (rotation * Eigen::Vector3f(p.x, p.y, p.z));
      if (!position.allFinite()) throw MeshError(path, "mesh has non-finite vertex positions");
      part.positions.push_back(position);
      Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
      if (source.HasNormals()) {
        const aiVector3D& n = source.mNormals[v];
        const Eigen::Vector3f rotated = rotation * Eigen::Vector3f(n.x, n.y, n.z);
        if (rotated.allFinite() && rotated.norm() > 1e-6f) normal = rotated.normalized();
      }
      part.normals.push_back(normal);
      if (source.HasTextureCoords(0)) {
        const aiVector3D& t = source.mTextureCoords[0][v];
        part.uvs.emplace_back(std::isfinite(t.x) ? t.x : 0.0f, std::isfinite(t.y) ? t.y : 0.0f);
      } else {
        part.uvs.emplace_back(0.0f, 0.0f);
      }
      asset.bounds.extend(position);
    }
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) part.indices.push_back(face.mIndices[k]);
    }
    if (!part.indices.empty()) asset.parts.push_back(std::move(part));
  }
  if (asset.parts.empty()) throw MeshError(path, "mesh file has no triangles");
  return asset;
}

std::shared_ptr<const MeshAsset> MeshCache::Get(const MeshRef& mesh) {
  for (const Entry& entry : entries_) {
    if (entry.ref.path == mesh.path && entry.ref.scale == mesh.scale && entry.ref.up == mesh.up) {
      return entry.asset;
    }
  }
  auto asset = std::make_shared<const MeshAsset>(LoadMeshAsset(mesh));
  entries_.push_back({mesh, asset});
  return asset;
}

namespace {

struct BoxMaterialSpec {
  const char* name;
  Eigen::Vector3f diffuse_rgb;
};

// Plain colours for `box:` structure; meshes carry their own materials and textures.
const std::vector<BoxMaterialSpec>& BoxMaterials() {
  static const std::vector<BoxMaterialSpec> kMaterials = {
      {"brick", {0.62f, 0.32f, 0.24f}},   {"concrete", {0.62f, 0.62f, 0.60f}},
      {"glass", {0.70f, 0.82f, 0.90f}},   {"metal", {0.55f, 0.57f, 0.60f}},
      {"plaster", {0.88f, 0.86f, 0.82f}}, {"stone", {0.72f, 0.68f, 0.60f}},
      {"white", {0.92f, 0.92f, 0.92f}},   {"wood", {0.55f, 0.38f, 0.22f}},
  };
  return kMaterials;
}

}  // namespace

const std::vector<std::string>& BoxMaterialNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const BoxMaterialSpec& m : BoxMaterials()) names.push_back(m.name);
    return names;
  }();
  return kNames;
}

MeshAsset MakeBoxAsset(const Eigen::Vector3d& size_m, const std::string& material) {
  const std::string name = material.empty() ? "concrete" : material;
  const auto& materials = BoxMaterials();
  const auto it = std::find_if(materials.begin(), materials.end(),
                               [&](const BoxMaterialSpec& m) { return name == m.name; });
  if (it == materials.end()) {
    std::string known;
    for (const std::string& n : BoxMaterialNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(Problem{.key = "material", .value = name, .expected = "one of " + known});
  }
  if (!(size_m.array() > 0.0).all() || !size_m.allFinite()) {
    throw InputError(Problem{.key = "box", .expected = "three finite sizes > 0 (metres)"});
  }
  MeshAsset asset;
  asset.path = "box:" + name;
  Material m;
  m.name = name;
  m.diffuse_rgb = it->diffuse_rgb;
  asset.materials.push_back(m);
  MeshPart part;
  const Eigen::Vector3f half = (0.5 * size_m).cast<float>();
  // Six faces, four vertices each so every face has its own normal; counter-clockwise seen
  // from outside. UVs in metres so textures (if a later material has one) tile at 1 m.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = static_cast<float>(sign);
      const auto base = static_cast<std::uint32_t>(part.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        Eigen::Vector3f p;
        p[axis] = sign * half[axis];
        p[a] = c[0] * half[a];
        p[b] = c[1] * half[b];
        part.positions.push_back(p);
        part.normals.push_back(normal);
        part.uvs.emplace_back((c[0] + 1) * half[a], (c[1] + 1) * half[b]);
        asset.bounds.extend(p);
      }
      // (a, b, axis) is right-handed, so corners in (a, b) order are CCW seen from +axis.
      const std::uint32_t order_pos[6] = {0, 1, 2, 0, 2, 3};
      const std::uint32_t order_neg[6] = {0, 2, 1, 0, 3, 2};
      for (std::uint32_t k : (sign > 0 ? order_pos : order_neg)) part.indices.push_back(base + k);
    }
  }
  asset.parts.push_back(std::move(part));
  return asset;
}

Eigen::Affine3d PlacementTransform(const Placement& placement) {
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  transform.translate(placement.xyz);
  transform.rotate(Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()));
  // Most placements are upright; skipping the identity keeps their transforms bit-identical
  // to the yaw-only ones.
  if (placement.pitch != 0.0) {
    transform.rotate(Eigen::AngleAxisd(placement.pitch, Eigen::Vector3d::UnitY()));
  }
  if (placement.roll != 0.0) {
    transform.rotate(Eigen::AngleAxisd(placement.roll, Eigen::Vector3d::UnitX()));
  }
  transform.scale(placement.scale);
  return transform;
}

}  // namespace semloc::scenes
