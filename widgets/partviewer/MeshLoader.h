// SPDX-License-Identifier: Apache-2.0
// Reads a mesh file (STL, DAE, OBJ, PLY, glTF, anything assimp reads) into one TriangleMesh.
#pragma once

#include "partviewer/TriangleMesh.h"

#include <filesystem>
#include <memory>
#include <string>

namespace snapid::widgets::partviewer {

/// The result of loading a mesh: the mesh or, when it failed, why (naming the file).
struct MeshLoadResult {
    std::shared_ptr<const TriangleMesh> mesh; ///< null when loading failed
    std::string error;
};

class MeshLoader {
public:
    /// Loads every mesh of the file's node tree, each with its node transforms applied, triangulated,
    /// with smooth normals where the file has none. Units are the file's (a COLLADA <unit> is
    /// applied); a COLLADA <up_axis> is ignored, as RViz does: a URDF mesh's coordinates are its
    /// link's frame. The caller applies the URDF scale.
    static MeshLoadResult load(const std::filesystem::path& file);
};

} // namespace snapid::widgets::partviewer
