#include "scene/assimp_import.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <new>
#include <utility>

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "scene/texture_image.h"

namespace app {
namespace {

namespace fs = std::filesystem;

// Assimp's load progress (0..1 of its own work) mapped to the first 80 % of ours; cancels the
// import when *cancel becomes true.
class ImportProgress : public Assimp::ProgressHandler {
public:
    ImportProgress(const SceneProgress& progress, const std::atomic<bool>* cancel) : progress_(progress), cancel_(cancel) {}
    bool Update(float percentage) override {
        if (progress_ && percentage >= 0.0f) progress_(0.8 * std::min(1.0, static_cast<double>(percentage)));
        return !(cancel_ && cancel_->load(std::memory_order_relaxed));
    }

private:
    const SceneProgress& progress_;
    const std::atomic<bool>* cancel_;
};

// Assimp's messages may span lines; the one-line form joins them.
std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major (a1..a4 the first row); glm is column-major.
    return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string meshLabel(const aiMesh& mesh, unsigned index) {
    std::string s = "mesh " + std::to_string(index);
    if (mesh.mName.length > 0) s += " '" + std::string(mesh.mName.C_Str()) + "'";
    return s;
}

// Decodes the base-colour texture of materials, once per texture path.
class TextureCache {
public:
    TextureCache(const aiScene& scene, const std::string& modelPath, const SceneLoadOptions& options, SceneModel& model,
                 std::vector<std::string>* warnings)
        : scene_(scene), dir_(fs::path(modelPath).parent_path()), options_(options), model_(model), warnings_(warnings) {}

    // The texture index for material `materialIndex`, or none (untextured, missing, unreadable).
    std::optional<std::size_t> forMaterial(unsigned materialIndex) {
        if (const auto it = byMaterial_.find(materialIndex); it != byMaterial_.end()) return it->second;
        std::optional<std::size_t> result;
        if (materialIndex < scene_.mNumMaterials) {
            const aiMaterial& mat = *scene_.mMaterials[materialIndex];
            aiString p;
            if (mat.GetTexture(aiTextureType_BASE_COLOR, 0, &p) == AI_SUCCESS ||
                mat.GetTexture(aiTextureType_DIFFUSE, 0, &p) == AI_SUCCESS)
                result = forPath(p.C_Str());
        }
        byMaterial_[materialIndex] = result;
        return result;
    }

private:
    std::optional<std::size_t> forPath(const std::string& name) {
        if (name.empty()) return std::nullopt;
        if (const auto it = byPath_.find(name); it != byPath_.end()) return it->second;
        std::string why;
        std::optional<SceneTexture> t;
        const std::size_t budget = options_.maxTextureBytes - std::min(options_.maxTextureBytes, used_);
        if (const aiTexture* e = scene_.GetEmbeddedTexture(name.c_str())) {
            if (e->mHeight == 0) {
                t = decodeTexture(reinterpret_cast<const unsigned char*>(e->pcData), e->mWidth, budget, &why);
            } else if (e->mWidth > static_cast<unsigned>(kMaxTextureSide) || e->mHeight > static_cast<unsigned>(kMaxTextureSide) ||
                       std::size_t{e->mWidth} * e->mHeight * 4 > budget) {
                why = "embedded image too large";
            } else {
                t.emplace();
                t->width = static_cast<int>(e->mWidth);
                t->height = static_cast<int>(e->mHeight);
                t->rgba.resize(std::size_t{e->mWidth} * e->mHeight * 4);
                for (std::size_t i = 0; i < std::size_t{e->mWidth} * e->mHeight; ++i) {
                    const aiTexel& x = e->pcData[i];
                    t->rgba[4 * i + 0] = x.r;
                    t->rgba[4 * i + 1] = x.g;
                    t->rgba[4 * i + 2] = x.b;
                    t->rgba[4 * i + 3] = x.a;
                }
            }
            if (t) t->source = name;
        } else if (name[0] == '*') {
            why = "names an embedded image the file does not have";
        } else {
            std::string slashed = name;  // Windows separators, as some OBJ and FBX exporters write them
            for (char& c : slashed)
                if (c == '\\') c = '/';
            fs::path file(slashed);
            if (file.is_relative()) file = dir_ / file;
            t = loadTextureFile(file.string(), budget, &why);
        }
        std::optional<std::size_t> index;
        if (t) {
            used_ += t->rgba.size();
            index = model_.textures.size();
            model_.textures.push_back(std::move(*t));
        } else if (warnings_) {
            warnings_->push_back("texture '" + name + "': " + why + " (the mesh keeps its base colour)");
        }
        byPath_[name] = index;
        return index;
    }

    const aiScene& scene_;
    fs::path dir_;
    const SceneLoadOptions& options_;
    SceneModel& model_;
    std::vector<std::string>* warnings_;
    std::map<unsigned, std::optional<std::size_t>> byMaterial_;
    std::map<std::string, std::optional<std::size_t>> byPath_;
    std::size_t used_ = 0;
};

glm::vec4 baseColourOf(const aiScene& scene, unsigned materialIndex) {
    if (materialIndex >= scene.mNumMaterials) return glm::vec4(1.0f);
    const aiMaterial& mat = *scene.mMaterials[materialIndex];
    aiColor4D c(1.0f, 1.0f, 1.0f, 1.0f);
    if (mat.Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS) {
        c = aiColor4D(1.0f, 1.0f, 1.0f, 1.0f);
        mat.Get(AI_MATKEY_COLOR_DIFFUSE, c);
    }
    glm::vec4 v(c.r, c.g, c.b, c.a);
    for (int i = 0; i < 4; ++i) v[i] = std::isfinite(v[i]) ? std::clamp(v[i], 0.0f, 1.0f) : 1.0f;
    return v;
}

// One use of a mesh by a node, with the node's global transform (already times the placement).
struct MeshUse {
    unsigned mesh;
    glm::dmat4 transform;
};

}  // namespace

bool assimpReadsExtension(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext.empty()) return false;
    Assimp::Importer importer;
    return importer.IsExtensionSupported(ext.c_str());
}

std::optional<SceneModel> importWithAssimp(const std::string& path, const glm::dmat4& placement,
                                           const SceneLoadOptions& options, const SceneProgress& progress,
                                           const std::atomic<bool>* cancel, bool* cancelled, std::string* error,
                                           std::vector<std::string>* warnings) {
    const auto fail = [&](std::string message) -> std::optional<SceneModel> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    const auto stopped = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
    if (cancelled) *cancelled = false;
    try {
        Assimp::Importer importer;
        ImportProgress handler(progress, cancel);
        importer.SetProgressHandler(&handler);
        const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                               aiProcess_SortByPType | aiProcess_ValidateDataStructure;
        const aiScene* scene = importer.ReadFile(path, flags);
        importer.SetProgressHandler(nullptr);  // the importer must not delete our handler
        if (stopped()) {
            if (cancelled) *cancelled = true;
            return std::nullopt;
        }
        if (!scene) {
            const std::string why = oneLine(importer.GetErrorString());
            return fail(why.empty() ? "cannot be read as a model" : "cannot be read: " + why);
        }
        if (!scene->mRootNode || scene->mNumMeshes == 0) return fail("no geometry (the file has no meshes)");

        // Every use of every mesh, with its global transform; the node tree walked without
        // recursion (a deep tree cannot overflow the stack).
        std::vector<MeshUse> uses;
        std::vector<std::pair<const aiNode*, glm::dmat4>> stack{{scene->mRootNode, placement * toGlm(scene->mRootNode->mTransformation)}};
        std::size_t triangles = 0, vertices = 0;
        while (!stack.empty()) {
            const auto [node, global] = stack.back();
            stack.pop_back();
            for (unsigned i = 0; i < node->mNumMeshes; ++i) {
                const unsigned m = node->mMeshes[i];
                if (m >= scene->mNumMeshes) return fail("a node names mesh " + std::to_string(m) + " of " + std::to_string(scene->mNumMeshes));
                uses.push_back({m, global});
                triangles += scene->mMeshes[m]->mNumFaces;
                vertices += scene->mMeshes[m]->mNumVertices;
                if (triangles > options.maxTriangles)
                    return fail("over " + std::to_string(options.maxTriangles) + " faces (the triangle budget)");
                if (vertices > options.maxTriangles * 3 + options.maxPoints)
                    return fail("over " + std::to_string(options.maxTriangles * 3 + options.maxPoints) + " vertices (the budget)");
            }
            for (unsigned c = 0; c < node->mNumChildren; ++c)
                if (node->mChildren[c]) stack.push_back({node->mChildren[c], global * toGlm(node->mChildren[c]->mTransformation)});
        }

        SceneModel model;
        TextureCache textures(*scene, path, options, model, warnings);
        bool warnedLines = false;
        for (std::size_t u = 0; u < uses.size(); ++u) {
            if (stopped()) {
                if (cancelled) *cancelled = true;
                return std::nullopt;
            }
            if (progress) progress(0.8 + 0.2 * static_cast<double>(u) / static_cast<double>(uses.size()));
            const aiMesh& mesh = *scene->mMeshes[uses[u].mesh];
            const glm::dmat4& xf = uses[u].transform;
            const glm::dmat3 normalXf = glm::transpose(glm::inverse(glm::dmat3(xf)));
            const std::string label = meshLabel(mesh, uses[u].mesh);
            if (!mesh.mVertices) continue;
            if (mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) {
                SceneMesh out;
                out.name = mesh.mName.C_Str();
                out.positions.resize(mesh.mNumVertices);
                for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                    const aiVector3D& v = mesh.mVertices[i];
                    const glm::dvec3 p(xf * glm::dvec4(v.x, v.y, v.z, 1.0));
                    if (!finite(p)) return fail(label + ": vertex " + std::to_string(i) + " has a NaN or infinite position");
                    out.positions[i] = glm::vec3(p);
                    model.bounds.add(p);
                }
                if (mesh.mNormals) {
                    out.normals.resize(mesh.mNumVertices);
                    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                        const aiVector3D& n = mesh.mNormals[i];
                        const glm::dvec3 w = normalXf * glm::dvec3(n.x, n.y, n.z);
                        const double len = glm::length(w);
                        // A degenerate face leaves a zero or NaN normal: any unit vector will do.
                        out.normals[i] = (std::isfinite(len) && len > 1e-20) ? glm::vec3(w / len) : glm::vec3(0, 0, 1);
                    }
                }
                if (mesh.mColors[0]) {
                    out.colours.resize(mesh.mNumVertices);
                    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                        const aiColor4D& c = mesh.mColors[0][i];
                        glm::vec4 v(c.r, c.g, c.b, c.a);
                        for (int k = 0; k < 4; ++k) v[k] = std::isfinite(v[k]) ? std::clamp(v[k], 0.0f, 1.0f) : 1.0f;
                        out.colours[i] = v;
                    }
                }
                if (mesh.mTextureCoords[0]) {
                    out.uvs.resize(mesh.mNumVertices);
                    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                        const aiVector3D& t = mesh.mTextureCoords[0][i];
                        out.uvs[i] = glm::vec2(std::isfinite(t.x) ? t.x : 0.0f, std::isfinite(t.y) ? t.y : 0.0f);
                    }
                }
                out.indices.reserve(std::size_t{mesh.mNumFaces} * 3);
                for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                    const aiFace& face = mesh.mFaces[f];
                    if (face.mNumIndices != 3) continue;  // a stray point or line in a triangle mesh
                    for (unsigned k = 0; k < 3; ++k) {
                        if (face.mIndices[k] >= mesh.mNumVertices)
                            return fail(label + ": face " + std::to_string(f) + " has index " + std::to_string(face.mIndices[k]) +
                                        " out of range (" + std::to_string(mesh.mNumVertices) + " vertices)");
                        out.indices.push_back(face.mIndices[k]);
                    }
                }
                if (out.indices.empty()) continue;
                out.baseColour = baseColourOf(*scene, mesh.mMaterialIndex);
                if (!out.uvs.empty()) out.texture = textures.forMaterial(mesh.mMaterialIndex);
                model.meshes.push_back(std::move(out));
            } else if (mesh.mPrimitiveTypes & aiPrimitiveType_POINT) {
                const glm::vec4 base = baseColourOf(*scene, mesh.mMaterialIndex);
                for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                    const aiVector3D& v = mesh.mVertices[i];
                    const glm::dvec3 p(xf * glm::dvec4(v.x, v.y, v.z, 1.0));
                    if (!finite(p)) return fail(label + ": point " + std::to_string(i) + " has a NaN or infinite position");
                    glm::vec4 c = base;
                    if (mesh.mColors[0]) c *= glm::vec4(mesh.mColors[0][i].r, mesh.mColors[0][i].g, mesh.mColors[0][i].b, mesh.mColors[0][i].a);
                    glm::u8vec4 b;
                    for (int k = 0; k < 4; ++k) b[k] = static_cast<std::uint8_t>(std::lround(255.0f * (std::isfinite(c[k]) ? std::clamp(c[k], 0.0f, 1.0f) : 1.0f)));
                    model.points.positions.push_back(glm::vec3(p));
                    model.points.colours.push_back(b);
                    model.bounds.add(p);
                }
            } else if (!warnedLines && warnings) {
                warnings->push_back("lines are left out (only triangles and points are drawn)");
                warnedLines = true;
            }
        }
        if (model.emptyGeometry()) return fail("no geometry (no triangles or points)");
        if (progress) progress(1.0);
        return model;
    } catch (const std::bad_alloc&) {
        return fail("out of memory while reading the model");
    } catch (const std::exception& e) {
        return fail("cannot be read: " + oneLine(e.what()));
    }
}

}  // namespace app
