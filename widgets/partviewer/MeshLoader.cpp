// SPDX-License-Identifier: Apache-2.0
#include "partviewer/MeshLoader.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace snapid::widgets::partviewer {

namespace {

Eigen::Affine3f toEigen(const aiMatrix4x4& m) {
    Eigen::Matrix4f e;
    e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return Eigen::Affine3f(e);
}

void collect(const aiScene& scene, const aiNode& node, const Eigen::Affine3f& parent, TriangleMesh& out) {
    const Eigen::Affine3f transform = parent * toEigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        const aiMesh& source = *scene.mMeshes[node.mMeshes[i]];
        if (!(source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        TriangleMesh part;
        part.positions.reserve(source.mNumVertices);
        for (unsigned v = 0; v < source.mNumVertices; ++v) {
            const aiVector3D& p = source.mVertices[v];
            part.positions.emplace_back(p.x, p.y, p.z);
            const aiVector3D n = source.mNormals ? source.mNormals[v] : aiVector3D(0, 0, 1);
            part.normals.emplace_back(n.x, n.y, n.z);
        }
        for (unsigned f = 0; f < source.mNumFaces; ++f) {
            const aiFace& face = source.mFaces[f];
            if (face.mNumIndices != 3) continue; // points and lines left by triangulation
            part.indices.insert(part.indices.end(), {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
        }
        out.append(part, transform);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

} // namespace

MeshLoadResult MeshLoader::load(const std::filesystem::path& file) {
    MeshLoadResult result;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        result.error = file.string() + ": no such mesh file";
        return result;
    }
    Assimp::Importer importer;
    // A ROS mesh's coordinates are its link's frame whatever <up_axis> says (RViz drops assimp's
    // Y-up conversion too); assimp's root transform then holds only the COLLADA <unit> scale.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene* scene = importer.ReadFile(
        file.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                           aiProcess_SortByPType);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        result.error = file.string() + ": cannot read the mesh (" + importer.GetErrorString() + ")";
        return result;
    }
    auto mesh = std::make_shared<TriangleMesh>();
    collect(*scene, *scene->mRootNode, Eigen::Affine3f::Identity(), *mesh);
    if (mesh->empty()) {
        result.error = file.string() + ": the mesh file holds no triangles";
        return result;
    }
    result.mesh = std::move(mesh);
    return result;
}

} // namespace snapid::widgets::partviewer
