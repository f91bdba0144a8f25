// SPDX-License-Identifier: Apache-2.0
#include "project/RegistryLock.h"

#include "method/MessageCatalogue.h"

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace snapid::project {

// flock() locks belong to the open file description, so two threads of one process that each
// open the file exclude each other just as two processes do; the kernel drops the lock when
// the holder dies, so a crashed deploy never leaves the registry locked.
RegistryLock::RegistryLock(const std::filesystem::path& lockFile) {
    _fd = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (_fd < 0) {
        const std::string error = snapid::systemErrorText(errno);
        throw std::runtime_error(snapid::formatMessage("registry.cannotOpenLock", {lockFile.string(), error}));
    }
    int result;
    do {
        result = ::flock(_fd, LOCK_EX);
    } while (result != 0 && errno == EINTR);
    if (result != 0) {
        const int error = errno;
        ::close(_fd);
        throw std::runtime_error(
            snapid::formatMessage("registry.cannotLock", {lockFile.string(), snapid::systemErrorText(error)}));
    }
}

RegistryLock::~RegistryLock() {
    if (_fd >= 0) ::close(_fd); // closing releases the lock
}

} // namespace snapid::project
