// SPDX-License-Identifier: Apache-2.0
#include "cellconfig/EmulatedPartSupply.h"

#include "cell/RobotArm.h"

#include <QTcpSocket>

namespace snapid::cell {

EmulatedPartSupply::EmulatedPartSupply(QString host, int dashboardPort, double timeout_ms)
    : _host(std::move(host)), _port(dashboardPort), _timeout_ms(timeout_ms) {}

QString EmulatedPartSupply::command(const QString& line) const {
    // One short connection per command: the arm's own dashboard session stays untouched.
    const QString where = QStringLiteral("emulator dashboard at %1:%2").arg(_host).arg(_port);
    const int timeout = static_cast<int>(_timeout_ms);
    QTcpSocket socket;
    socket.connectToHost(_host, static_cast<quint16>(_port));
    if (!socket.waitForConnected(timeout))
        throw ArmError((where + ": " + socket.errorString()).toStdString());
    auto readLine = [&]() {
        while (!socket.canReadLine())
            if (!socket.waitForReadyRead(timeout))
                throw ArmError((where + ": no reply to '" + line + "'").toStdString());
        return QString::fromUtf8(socket.readLine()).trimmed();
    };
    readLine(); // the greeting
    socket.write((line + "\n").toUtf8());
    const QString reply = readLine();
    socket.write("quit\n");
    socket.waitForBytesWritten(timeout);
    if (reply.startsWith(QLatin1String("could not understand")))
        throw ArmError((where + ": not a SnapID emulator (it does not know '" + line +
                        "'); on a real cell the operator supplies the parts").toStdString());
    if (reply.startsWith(QLatin1String("Failed")))
        throw ArmError((where + ": " + reply).toStdString());
    return reply;
}

void EmulatedPartSupply::resetPart(std::uint64_t trialSeed) {
    command(QStringLiteral("snapid reset-part %1").arg(trialSeed));
}

bool EmulatedPartSupply::partSeated() const {
    return command(QStringLiteral("snapid part-seated")).endsWith(QLatin1String("true"));
}

} // namespace snapid::cell
