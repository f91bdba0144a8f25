// SPDX-License-Identifier: Apache-2.0
// Turns a URDF mesh filename (package://, file://, absolute or relative) into a file on disk.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace snapid::widgets::partviewer {

/// Where a mesh reference led: the file, or nothing and a message naming what was looked for.
struct ResolvedMeshPath {
    std::optional<std::filesystem::path> file;
    std::string error;
};

/// The rules (in this order):
/// - `package://NAME/REST`: NAME is looked up in every folder of ROS_PACKAGE_PATH as ROS does (a
///   folder that is NAME itself, holds NAME, or holds a package.xml-marked folder NAME a few levels
///   down), then in the folders above the URDF (an ancestor called NAME, or an ancestor holding a
///   folder NAME); the first package folder holding REST wins.
/// - `file://PATH` and absolute paths: as they are.
/// - anything else: relative to the URDF's folder.
class MeshPathResolver {
public:
    /// `rosPackagePath`: the ROS_PACKAGE_PATH value (':'-separated); by default the environment's.
    explicit MeshPathResolver(std::filesystem::path urdfFolder, std::optional<std::string> rosPackagePath = {});

    ResolvedMeshPath resolve(const std::string& filename) const;

    /// The candidate folders for package NAME, in search order (for messages and tests).
    std::vector<std::filesystem::path> packageCandidates(const std::string& name) const;

private:
    std::filesystem::path _urdfFolder;
    std::vector<std::filesystem::path> _rosRoots;
};

} // namespace snapid::widgets::partviewer
