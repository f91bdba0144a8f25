// SPDX-License-Identifier: Apache-2.0
// Running the real `snapid` binary from a test: its exit code and both output streams.
#pragma once

#include <QString>
#include <QStringList>

namespace snapid::testing {

struct CliRun {
    int exitCode = -1; ///< -1 when the program did not start or did not finish in time
    QString out;
    QString err;
};

/// Runs `snapid ARGS` (the binary of this build) and waits up to `timeout_ms` for it to finish.
CliRun runSnapid(const QStringList& args, int timeout_ms = 120000);

} // namespace snapid::testing
