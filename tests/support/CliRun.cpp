// SPDX-License-Identifier: Apache-2.0
#include "CliRun.h"

#include <QProcess>

namespace snapid::testing {

CliRun runSnapid(const QStringList& args, int timeout_ms) {
    QProcess p;
    p.start(QStringLiteral(SNAPID_CLI), args);
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(5000);
        return {-1, QString::fromUtf8(p.readAllStandardOutput()),
                QStringLiteral("snapid did not finish in %1 ms: %2").arg(timeout_ms).arg(args.join(QLatin1Char(' ')))};
    }
    const int code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return {code, QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

} // namespace snapid::testing
