// SPDX-License-Identifier: Apache-2.0
#include "partviewer/MeshPathResolver.h"

#include <cstdlib>
#include <sstream>

namespace snapid::widgets::partviewer {

namespace fs = std::filesystem;

namespace {

constexpr int kPackageSearchDepth = 4; // rospack crawls whole trees; a few levels cover workspaces

bool isDirectory(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// A package.xml-marked folder called `name` below `root`, breadth first, at most `depth` levels.
std::optional<fs::path> findPackageBelow(const fs::path& root, const std::string& name, int depth) {
    std::vector<fs::path> level{root};
    for (int d = 0; d < depth && !level.empty(); ++d) {
        std::vector<fs::path> next;
        for (const auto& folder : level) {
            std::error_code ec;
            for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
                if (!it->is_directory(ec)) continue;
                const fs::path sub = it->path();
                if (sub.filename() == name && isFile(sub / "package.xml")) return sub;
                if (sub.filename().string().starts_with('.')) continue;
                next.push_back(sub);
            }
        }
        level = std::move(next);
    }
    return std::nullopt;
}

} // namespace

MeshPathResolver::MeshPathResolver(fs::path urdfFolder, std::optional<std::string> rosPackagePath)
    : _urdfFolder(std::move(urdfFolder)) {
    if (!rosPackagePath) {
        const char* env = std::getenv("ROS_PACKAGE_PATH");
        rosPackagePath = env ? std::string(env) : std::string();
    }
    std::stringstream in(*rosPackagePath);
    for (std::string item; std::getline(in, item, ':');)
        if (!item.empty()) _rosRoots.emplace_back(item);
}

std::vector<fs::path> MeshPathResolver::packageCandidates(const std::string& name) const {
    std::vector<fs::path> out;
    for (const auto& root : _rosRoots) {
        if (root.filename() == name || (root.filename().empty() && root.parent_path().filename() == name))
            out.push_back(root);
        if (isDirectory(root / name)) out.push_back(root / name);
        if (auto below = findPackageBelow(root, name, kPackageSearchDepth)) out.push_back(*below);
    }
    fs::path folder = fs::absolute(_urdfFolder).lexically_normal();
    while (true) {
        if (folder.filename() == name) out.push_back(folder);
        if (isDirectory(folder / name)) out.push_back(folder / name);
        if (!folder.has_parent_path() || folder.parent_path() == folder) break;
        folder = folder.parent_path();
    }
    return out;
}

ResolvedMeshPath MeshPathResolver::resolve(const std::string& filename) const {
    ResolvedMeshPath result;
    const std::string packageScheme = "package://";
    const std::string fileScheme = "file://";
    if (filename.starts_with(packageScheme)) {
        const std::string rest = filename.substr(packageScheme.size());
        const auto slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
        const auto candidates = packageCandidates(name);
        for (const auto& package : candidates)
            if (isFile(package / inside)) {
                result.file = package / inside;
                return result;
            }
        std::ostringstream why;
        if (candidates.empty())
            why << "mesh " << filename << " not found: no package '" << name << "' on ROS_PACKAGE_PATH ("
                << (_rosRoots.empty() ? std::string("unset") : std::to_string(_rosRoots.size()) + " folders")
                << ") and no folder '" << name << "' above " << _urdfFolder.string();
        else
            why << "mesh " << filename << " not found: package '" << name << "' (" << candidates.front().string()
                << (candidates.size() > 1 ? " and others" : "") << ") has no file " << inside;
        result.error = why.str();
        return result;
    }
    fs::path path = filename.starts_with(fileScheme) ? fs::path(filename.substr(fileScheme.size())) : fs::path(filename);
    if (path.is_relative()) path = _urdfFolder / path;
    if (isFile(path))
        result.file = path.lexically_normal();
    else
        result.error = "mesh " + filename + " not found: no file " + path.lexically_normal().string();
    return result;
}

} // namespace snapid::widgets::partviewer
