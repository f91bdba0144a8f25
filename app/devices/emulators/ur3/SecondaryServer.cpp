// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/SecondaryServer.h"

#include "emulators/ur3/EmulatedUrController.h"

#include "protocol/ur/UrScriptSubset.h"

#include <QLoggingCategory>
#include <QTcpSocket>

#include <stdexcept>

Q_LOGGING_CATEGORY(lcSecondaryServer, "snapid.emulator.ur3.secondary")

namespace snapid::emulators {

namespace {
const char* kBufferProperty = "snapidProgramText";
}

SecondaryServer::SecondaryServer(EmulatedUrController& controller, const SecondaryServerSettings& settings, QObject* parent)
    : QObject(parent), _controller(controller), _settings(settings) {
    connect(&_server, &QTcpServer::newConnection, this, &SecondaryServer::onNewConnection);
}

void SecondaryServer::listen() {
    if (!_server.listen(_settings.bindAddress, _settings.port))
        throw std::runtime_error("UR3 emulator: cannot listen for URScript (secondary) on " +
                                 _settings.bindAddress.toString().toStdString() + ":" + std::to_string(_settings.port) + ": " +
                                 _server.errorString().toStdString());
    qCInfo(lcSecondaryServer).noquote() << "secondary (URScript) server listening on"
                                        << _settings.bindAddress.toString() + ":" + QString::number(port())
                                        << (_settings.bindAddress.isLoopback() ? "(loopback only)" : "(reachable from the network)");
}

void SecondaryServer::dropAllConnections() {
    for (QTcpSocket* socket : _server.findChildren<QTcpSocket*>()) socket->abort();
}

void SecondaryServer::onNewConnection() {
    while (QTcpSocket* socket = _server.nextPendingConnection()) {
        connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] {
            while (socket->canReadLine()) onLine(socket, socket->readLine());
            if (socket->bytesAvailable() > qint64(protocol::kUrScriptMaxProgramBytes)) refuseOversized(socket);
        });
    }
}

void SecondaryServer::onLine(QTcpSocket* socket, const QByteArray& line) {
    QByteArray program = socket->property(kBufferProperty).toByteArray();
    const QByteArray trimmedRight = QByteArray(line).replace('\r', "").trimmed();
    if (program.isEmpty()) {
        if (line.startsWith("def ") || line.startsWith("sec ")) program = line;
        else if (!trimmedRight.isEmpty())
            qCWarning(lcSecondaryServer).noquote() << "ignored a line outside a program:" << QString::fromUtf8(trimmedRight);
        socket->setProperty(kBufferProperty, program);
        return;
    }
    program += line;
    if (program.size() > qsizetype(protocol::kUrScriptMaxProgramBytes)) return refuseOversized(socket);
    const bool closes = line.startsWith("end") && trimmedRight == "end";
    socket->setProperty(kBufferProperty, closes ? QByteArray() : program);
    if (!closes) return;
    ++_programsReceived;
    const std::string error = _controller.startProgram(program.toStdString());
    const QByteArray header = program.left(program.indexOf('\n'));
    emit programReceived(QString::fromUtf8(header.mid(4, header.indexOf('(') - 4)), QString::fromStdString(error));
}

// A program that never ends (no `end` line, or no newline at all) would grow the buffer without
// bound: it is refused like a bad program and the connection closed.
void SecondaryServer::refuseOversized(QTcpSocket* socket) {
    const QByteArray program = socket->property(kBufferProperty).toByteArray();
    const QByteArray header = program.left(program.indexOf('\n'));
    const QString error = QStringLiteral("program longer than %1 bytes without 'end' refused; connection closed")
                              .arg(protocol::kUrScriptMaxProgramBytes);
    qCWarning(lcSecondaryServer).noquote() << error;
    ++_programsReceived;
    socket->setProperty(kBufferProperty, QByteArray());
    socket->abort();
    emit programReceived(QString::fromUtf8(header.mid(4, header.indexOf('(') - 4)), error);
}

} // namespace snapid::emulators
