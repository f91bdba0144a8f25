// SPDX-License-Identifier: Apache-2.0
#include "project/ModelRegistry.h"

#include "project/Project.h"
#include "project/RegistryLock.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/JsonField.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <system_error>

#include <fcntl.h>
#include <stdio.h>

namespace snapid::project {

namespace fs = std::filesystem;
using nlohmann::json;

namespace detail {
namespace {
std::atomic<void (*)(const char*)> deployStepHook{nullptr};
}
void setDeployStepHookForTesting(void (*hook)(const char* step)) { deployStepHook = hook; }
} // namespace detail

namespace {

void reachedStep(const char* step) {
    if (auto* hook = detail::deployStepHook.load()) hook(step);
}

/// Removes a temporary version folder unless it was renamed into place.
class TemporaryFolder {
public:
    explicit TemporaryFolder(fs::path path) : _path(std::move(path)) {}
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    ~TemporaryFolder() {
        if (_path.empty()) return;
        std::error_code ignored;
        fs::remove_all(_path, ignored);
    }
    const fs::path& path() const { return _path; }
    void release() { _path.clear(); }

private:
    fs::path _path;
};

enum class RenameResult { Done, TargetExists };

/// Renames `from` to `to` unless `to` exists, in one step where the kernel can (renameat2
/// RENAME_NOREPLACE): a second writer that ignored the lock still cannot take the same number.
RenameResult renameWithoutReplacing(const fs::path& from, const fs::path& to) {
#ifdef RENAME_NOREPLACE
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0)
        return RenameResult::Done;
    if (errno == EEXIST) return RenameResult::TargetExists;
    if (errno != EINVAL && errno != ENOSYS) {
        const std::string error = snapid::systemErrorText(errno);
        throw std::runtime_error(snapid::formatMessage("file.cannotRename", {from.string(), to.string(), error}));
    }
#endif
    // No RENAME_NOREPLACE here: the registry lock already keeps writers apart.
    if (fs::exists(to)) return RenameResult::TargetExists;
    fs::rename(from, to);
    return RenameResult::Done;
}

std::string entryText(const RegistryEntry& entry) {
    try {
        return registryEntryJson(entry).dump(2) + "\n";
    } catch (const json::exception&) {
        // nlohmann refuses strings that are not UTF-8; the note is the only free text.
        throw snapid::DataError(snapid::formatMessage(
            "json.field", {snapid::formatMessage("registry.entryWhere"), "note", snapid::formatMessage("registry.notUtf8")}));
    }
}

} // namespace

ModelRegistry::ModelRegistry(const Project& project) : _folder(project.modelsFolder()) {}
ModelRegistry::ModelRegistry(fs::path modelsFolder) : _folder(std::move(modelsFolder)) {}

std::string ModelRegistry::versionName(int version) {
    char name[32];
    std::snprintf(name, sizeof name, "v%04d", version);
    return name;
}

std::optional<int> ModelRegistry::parseVersion(std::string_view text) {
    if (!text.empty() && (text.front() == 'v' || text.front() == 'V')) text.remove_prefix(1);
    if (text.empty() || text.size() > 9) return std::nullopt;
    int version = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), version);
    if (error != std::errc() || end != text.data() + text.size() || version < 1) return std::nullopt;
    return version;
}

std::vector<int> ModelRegistry::versions() const {
    std::vector<int> out;
    std::error_code ec;
    for (fs::directory_iterator it(_folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name.front() != 'v' || !it->is_directory()) continue;
        // Only canonical names (v0002, not v2 or v00002): one folder per version.
        const auto version = parseVersion(name);
        if (version && versionName(*version) == name) out.push_back(*version);
    }
    std::sort(out.begin(), out.end());
    return out;
}

RegistryEntry ModelRegistry::entry(int version) const {
    const fs::path folder = versionFolder(version);
    if (!fs::is_directory(folder))
        throw snapid::DataError(folder.string() + ": no model version " + versionName(version) +
                                " in the registry");
    const fs::path file = folder / "entry.json";
    RegistryEntry e = readRegistryEntry(file);
    if (e.version != version)
        throw snapid::DataError(file.string() + ": version: " + std::to_string(e.version) +
                                " does not match its folder " + versionName(version));
    return e;
}

std::vector<RegistryEntry> ModelRegistry::entries() const {
    std::vector<RegistryEntry> out;
    for (int version : versions()) out.push_back(entry(version));
    return out;
}

ModelRegistry::State ModelRegistry::readState() const {
    State state;
    const fs::path file = registryFile();
    if (!fs::exists(file)) return state;
    const json document = snapid::readJsonFile(file, snapid::formatMessage("file.modelRegistry"));
    snapid::JsonField fields(document, file.string());
    if (fields.text("format") != kFormat) fields.fail("format", snapid::formatMessage("json.expectedQuoted", {kFormat}));
    const int formatVersion = fields.integer("format_version");
    if (formatVersion != kFormatVersion)
        fields.fail("format_version", snapid::formatMessage("json.versionNotSupported",
                                                           {std::to_string(formatVersion), std::to_string(kFormatVersion)}));
    if (!fields.has("active_version")) fields.fail("active_version", snapid::formatMessage("json.missing"));
    if (!fields.member("active_version").isNull()) {
        const int active = fields.integer("active_version");
        if (active < 1) fields.fail("active_version", snapid::formatMessage("registry.activeVersion"));
        state.active = active;
    }
    if (fields.has("history")) {
        for (const snapid::JsonField& event : fields.member("history").elements()) {
            RegistryEvent e;
            e.version = event.integer("version");
            e.at = event.text("at");
            e.action = event.text("action");
            if (e.action != "deploy" && e.action != "activate")
                event.fail("action", snapid::formatMessage("registry.action", {e.action}));
            state.history.push_back(std::move(e));
        }
    }
    return state;
}

void ModelRegistry::writeState(const State& state) const {
    json history = json::array();
    for (const RegistryEvent& e : state.history)
        history.push_back({{"version", e.version}, {"at", e.at}, {"action", e.action}});
    const json document = {{"format", kFormat},
                           {"format_version", kFormatVersion},
                           {"active_version", state.active ? json(*state.active) : json(nullptr)},
                           {"updated_at", snapid::utcNowIso8601()},
                           {"history", std::move(history)}};
    snapid::writeFileAtomically(registryFile(), document.dump(2) + "\n");
}

std::optional<int> ModelRegistry::activeVersion() const {
    const State state = readState();
    if (state.active && !fs::is_directory(versionFolder(*state.active)))
        throw snapid::DataError(registryFile().string() + ": active_version: version " +
                                std::to_string(*state.active) + " has no folder " +
                                versionFolder(*state.active).string());
    return state.active;
}

std::vector<RegistryEvent> ModelRegistry::history() const { return readState().history; }

snapid::Model ModelRegistry::load(int version) const {
    if (!fs::is_directory(versionFolder(version)))
        throw snapid::DataError(versionFolder(version).string() + ": no model version " +
                                versionName(version) + " in the registry");
    return snapid::loadModel(modelFile(version));
}

int ModelRegistry::deploy(const snapid::Model& model, const RegistryEntry& info) {
    // Everything that can be refused is checked before the registry is touched.
    const json modelDocument = snapid::modelToJson(model);
    const snapid::Model reread = snapid::modelFromJson(modelDocument, "model to deploy");
    if (snapid::modelToJson(reread) != modelDocument)
        throw snapid::DataError("model to deploy: does not survive a save and load unchanged");
    RegistryEntry entry = info;
    if (entry.source.empty()) entry.source = "trained";
    if (!isKnownModelSource(entry.source))
        throw snapid::DataError("model registry entry: source: \"" + entry.source +
                                "\" is not trained, edited or imported");
    if (entry.settings.is_null() || entry.settings.empty()) entry.settings = modelDocument.at("settings");
    if (!entry.settings.is_object()) throw snapid::DataError("model registry entry: settings: expected an object");
    if (entry.datasetDigest.empty()) entry.datasetDigest = model.metadata.datasetDigest;
    if (!entry.report.is_null() && !entry.report.is_object())
        throw snapid::DataError("model registry entry: report: expected an object or null");
    entry.deployedAt = snapid::utcNowIso8601();
    entry.version = 1;
    registryEntryFromJson(json::parse(entryText(entry)), "model registry entry"); // same rules as a read

    std::error_code ec;
    fs::create_directories(_folder, ec);
    if (ec) throw snapid::DataError(snapid::formatMessage("registry.cannotCreateFolder", {_folder.string(), snapid::systemErrorText(ec)}));
    const RegistryLock lock(_folder / kLockFile);
    snapid::removeStaleTemporaries(_folder); // of deploys that crashed
    State state = readState();               // a bad registry.json is reported, not overwritten

    // Past the highest folder and the highest number in the history: a version folder removed
    // by hand does not give its number to another model.
    int version = 1;
    for (int existing : versions()) version = std::max(version, existing + 1);
    for (const RegistryEvent& event : state.history) version = std::max(version, event.version + 1);
    TemporaryFolder temporary(snapid::temporarySiblingPath(versionFolder(version)));
    fs::create_directory(temporary.path(), ec);
    if (ec) throw snapid::DataError(snapid::formatMessage("file.cannotCreateIn", {temporary.path().string(), snapid::systemErrorText(ec)}));
    snapid::saveModel(model, temporary.path() / "model.json");
    // The model as it will be read back: validated from the disk before it becomes a version.
    snapid::loadModel(temporary.path() / "model.json");
    for (;;) {
        entry.version = version;
        snapid::writeFileAndSync(temporary.path() / "entry.json", entryText(entry));
        snapid::syncDirectory(temporary.path());
        reachedStep("written");
        if (renameWithoutReplacing(temporary.path(), versionFolder(version)) == RenameResult::Done) break;
        ++version; // taken by a writer that did not hold the lock
    }
    temporary.release();
    snapid::syncDirectory(_folder);
    reachedStep("renamed");

    state.active = version;
    state.history.push_back({version, entry.deployedAt, "deploy"});
    writeState(state);
    return version;
}

void ModelRegistry::activate(int version) {
    const RegistryLock lock(_folder / kLockFile);
    State state = readState();
    entry(version); // exists, and its entry reads
    load(version);  // and its model loads: never activate what the Studio cannot open
    state.active = version;
    state.history.push_back({version, snapid::utcNowIso8601(), "activate"});
    writeState(state);
}

void ModelRegistry::setNote(int version, const std::string& note) {
    const RegistryLock lock(_folder / kLockFile);
    RegistryEntry e = entry(version);
    e.note = note;
    snapid::writeFileAtomically(versionFolder(version) / "entry.json", entryText(e));
}

} // namespace snapid::project
