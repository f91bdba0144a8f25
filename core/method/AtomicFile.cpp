// SPDX-License-Identifier: Apache-2.0
#include "method/AtomicFile.h"

#include "method/MessageCatalogue.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1) // linux/fs.h; older glibc headers lack it
#endif

namespace fs = std::filesystem;

namespace snapid {

// Crash safety follows the usual POSIX recipe: a rename within one directory is atomic, but it is
// only durable once the directory itself is fsynced, and the renamed file's data only once the
// file was fsynced before the rename. Without the first fsync a crash can leave a complete-looking
// name pointing at an empty or partial file (the classic ext4 delayed-allocation surprise).

namespace {

constexpr std::string_view kTemporaryTag = ".snapid-tmp-";

/// `id`: one of the catalogue's "file.*" messages about a path and the system's error.
[[noreturn]] void failWithErrno(std::string_view id, const fs::path& path, int error) {
    throw std::runtime_error(formatMessage(id, {path.string(), systemErrorText(error)}));
}

/// Closes a POSIX file descriptor on scope exit.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : _fd(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (_fd >= 0) ::close(_fd);
    }
    int get() const { return _fd; }
    /// Closes now and reports close()'s error (on NFS a write error may only show up here).
    int close() {
        const int result = ::close(_fd);
        _fd = -1;
        return result;
    }

private:
    int _fd;
};

fs::path directoryOf(const fs::path& file) {
    const fs::path parent = file.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

/// Writes, fsyncs (when asked) and closes `fd`; returns 0 or the errno of the first failure.
int writeAndClose(FileDescriptor& fd, std::string_view content, bool sync) {
    const char* data = content.data();
    size_t remaining = content.size();
    while (remaining > 0) {
        const ssize_t written = ::write(fd.get(), data, remaining);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += written;
        remaining -= size_t(written);
    }
    if (sync && ::fsync(fd.get()) != 0) return errno;
    if (fd.close() != 0) return errno;
    return 0;
}

/// Parses the pid out of a temporary's name, or returns 0 when the name is not a temporary.
pid_t temporaryOwner(const std::string& name) {
    if (name.empty() || name[0] != '.') return 0;
    const size_t tag = name.rfind(kTemporaryTag);
    if (tag == std::string::npos) return 0;
    const char* first = name.data() + tag + kTemporaryTag.size();
    const char* last = name.data() + name.size();
    long pid = 0;
    const auto [end, error] = std::from_chars(first, last, pid);
    if (error != std::errc() || end == last || *end != '-' || pid <= 0) return 0;
    return pid_t(pid);
}

bool processIsRunning(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

} // namespace

fs::path temporarySiblingPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    thread_local std::mt19937_64 random{std::random_device{}()};
    const fs::path named = target.filename().empty() ? target.parent_path() : target; // "dir/"
    char suffix[64];
    std::snprintf(suffix, sizeof suffix, "%ld-%u-%08llx", long(::getpid()), counter.fetch_add(1),
                  static_cast<unsigned long long>(random() & 0xffffffffu));
    std::string name(1, '.'); // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + s
    name += named.filename().string();
    name += kTemporaryTag;
    name += suffix;
    return directoryOf(named) / name;
}

int removeStaleTemporaries(const fs::path& directory) {
    int removed = 0;
    std::error_code error;
    for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
        const pid_t owner = temporaryOwner(it->path().filename().string());
        if (owner == 0 || owner == ::getpid() || processIsRunning(owner)) continue;
        std::error_code removeError;
        if (fs::remove_all(it->path(), removeError) > 0 && !removeError) ++removed;
    }
    return removed;
}

void syncDirectory(const fs::path& directory) {
    FileDescriptor fd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (fd.get() < 0) failWithErrno("file.cannotOpenDirectory", directory, errno);
    if (::fsync(fd.get()) != 0) failWithErrno("file.cannotFlushDirectory", directory, errno);
}

void writeFileAndSync(const fs::path& file, std::string_view content) {
    FileDescriptor fd(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
    if (fd.get() < 0) failWithErrno("file.cannotCreate", file, errno);
    if (const int error = writeAndClose(fd, content, true)) failWithErrno("file.cannotWrite", file, error);
}

void writeFileUnsynced(const fs::path& file, std::string_view content) {
    FileDescriptor fd(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
    if (fd.get() < 0) failWithErrno("file.cannotCreate", file, errno);
    if (const int error = writeAndClose(fd, content, false)) failWithErrno("file.cannotWrite", file, error);
}

void syncFileSystemOf(const fs::path& path) {
    // Since Linux 5.8 syncfs() also reports write-back errors of the files it flushes.
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) failWithErrno("file.cannotOpen", path, errno);
    if (::syncfs(fd.get()) != 0) failWithErrno("file.cannotFlushFileSystem", path, errno);
}

void writeFileAtomically(const fs::path& file, std::string_view content) {
    const fs::path temporary = temporarySiblingPath(file);
    FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
    if (fd.get() < 0) failWithErrno("file.cannotWrite", file, errno);

    // Keep the permissions of the file being replaced (a rename would otherwise reset them).
    struct stat existing {};
    if (::stat(file.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
        ::fchmod(fd.get(), existing.st_mode & 07777);

    int error = writeAndClose(fd, content, true);
    if (error == 0 && ::rename(temporary.c_str(), file.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(temporary.c_str());
        failWithErrno("file.cannotWrite", file, error);
    }
    syncDirectory(directoryOf(file));
}

bool exchangePaths(const fs::path& a, const fs::path& b) {
    // The raw system call: glibc gained the renameat2 wrapper only in 2.28.
    if (::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0)
        return true;
    const int error = errno;
    if (error == EINVAL || error == ENOSYS || error == ENOTSUP) return false;
    throw std::runtime_error(formatMessage("file.cannotExchange", {a.string(), b.string(), systemErrorText(error)}));
}

} // namespace snapid
