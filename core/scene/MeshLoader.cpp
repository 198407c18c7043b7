#include "scene/MeshLoader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

namespace mex {

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             const Eigen::Vector3d& scale, TriangleMesh& out) {
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
        const auto offset = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < m->mNumVertices; ++v) {
            const aiVector3D p = T * m->mVertices[v];
            out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
        }
        for (unsigned f = 0; f < m->mNumFaces; ++f) {
            const aiFace& face = m->mFaces[f];
            if (face.mNumIndices != 3)
                continue;  // points and lines carry no volume
            out.faces.push_back(
                {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        collect(scene, node->mChildren[c], T, scale, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                                             std::string* error, MeshAxes axes) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;
    std::ostringstream key;
    key << path << '|' << scale.x() << ',' << scale.y() << ',' << scale.z() << '|'
        << meshAxesName(axes);
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key.str()); it != cache.end())
        return it->second;

    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (error)
            *error = "mesh file not found: " + path;
        return nullptr;
    }
    Assimp::Importer importer;
    // URDF meshes are Z-up in metres; keep assimp from rotating Collada files to Y-up
    // unless the file is meant to be read as assimp (and OMPL.app) reads it.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, axes == MeshAxes::File);
    // Read as OMPL.app reads, its post-processing included: which vertices are
    // joined decides their mean, the point OMPL.app moves its robots by.
    const unsigned steps =
        axes == MeshAxes::Assimp
            ? aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                  aiProcess_SortByPType | aiProcess_OptimizeGraph
            : aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
    const aiScene* scene = importer.ReadFile(path, steps);
    if (!scene || !scene->mRootNode) {
        if (error)
            *error = "cannot read mesh " + path + ": " + importer.GetErrorString();
        return nullptr;
    }
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->path = path;
    mesh->scale = scale;
    mesh->axes = axes;
    collect(scene, scene->mRootNode, aiMatrix4x4(), scale, *mesh);
    if (mesh->faces.empty()) {
        if (error)
            *error = "mesh " + path + " contains no triangles";
        return nullptr;
    }
    cache.emplace(key.str(), mesh);
    return mesh;
}

}  // namespace mex
