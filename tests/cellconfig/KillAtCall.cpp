// SPDX-License-Identifier: Apache-2.0
// LD_PRELOAD library of the kill-anywhere test: SNAPID_KILL_AT="rename:3" kills the process with
// SIGKILL just before its 3rd rename() (or fsync, syncfs): the steps of an atomic save (write a
// temporary, fsync it, rename it over the target, fsync the directory; syncfs for a trial's phase
// files). SNAPID_KILL_COUNTS=FILE writes how many of each the process made, at exit, so the test
// can draw moments inside a run.
#include <dlfcn.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

constexpr const char* kOperations[] = {"fsync", "syncfs", "rename"};
std::atomic<long> gCounts[3];
int gKillOperation = -1;
long gKillAt = 0;

void writeCounts() {
    const char* file = std::getenv("SNAPID_KILL_COUNTS");
    if (!file) return;
    if (FILE* out = std::fopen(file, "w")) {
        for (int i = 0; i < 3; ++i) std::fprintf(out, "%s %ld\n", kOperations[i], gCounts[i].load());
        std::fclose(out);
    }
}

__attribute__((constructor)) void readSettings() {
    if (const char* at = std::getenv("SNAPID_KILL_AT")) {
        const std::string spec = at;
        const auto colon = spec.find(':');
        for (int i = 0; i < 3; ++i)
            if (spec.compare(0, colon, kOperations[i]) == 0) gKillOperation = i;
        gKillAt = std::atol(spec.c_str() + colon + 1);
    }
    std::atexit(writeCounts);
}

void count(int operation) {
    const long n = ++gCounts[operation];
    if (operation == gKillOperation && n == gKillAt) ::kill(::getpid(), SIGKILL);
}

template <class F>
F real(const char* name) {
    return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

} // namespace

extern "C" int fsync(int fd) {
    count(0);
    static const auto next = real<int (*)(int)>("fsync");
    return next(fd);
}

extern "C" int syncfs(int fd) {
    count(1);
    static const auto next = real<int (*)(int)>("syncfs");
    return next(fd);
}

extern "C" int rename(const char* from, const char* to) {
    count(2);
    static const auto next = real<int (*)(const char*, const char*)>("rename");
    return next(from, to);
}
