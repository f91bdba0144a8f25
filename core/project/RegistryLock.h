// SPDX-License-Identifier: Apache-2.0
// An exclusive lock on the model registry (flock on models/.registry.lock): deploys and
// activations of every thread and process of the machine take turns.
#pragma once

#include <filesystem>

namespace snapid::project {

class RegistryLock {
public:
    /// Blocks until the lock on `lockFile` is held (the file is created when missing).
    /// Throws std::runtime_error naming the file when it cannot be opened or locked.
    explicit RegistryLock(const std::filesystem::path& lockFile);
    ~RegistryLock();
    RegistryLock(const RegistryLock&) = delete;
    RegistryLock& operator=(const RegistryLock&) = delete;

private:
    int _fd = -1;
};

} // namespace snapid::project
