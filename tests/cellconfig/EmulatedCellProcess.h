// SPDX-License-Identifier: Apache-2.0
// The end-to-end suites' side of `snapid emulate ur3`: start it on free ports, write a cell
// description for it, run snapid commands against it, read the datasets they write and the
// emulator's log of injected faults and stops.
#pragma once

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTemporaryFile>

#include <optional>

namespace snapid::tests {

inline const QString kSnapid = QStringLiteral(SNAPID_CLI);

struct Emulator {
    QProcess process;
    QMap<QString, int> ports; // "RTDE", "secondary", "dashboard", "URCap"
    QString serialPty;        // with --ft300-pty: the sensor's pseudo-terminal
    QTemporaryFile log;       // the emulator's stderr: injected faults, stopl, programs

    /// `timeScale` 3 runs campaigns three times faster; the host then sees every duration shortened
    /// (its clocks are wall clocks), which leaves states and outcomes alone but not t_span.
    bool start(const QStringList& faults = {}, const QString& timeScale = "3") {
        if (!log.open()) return false;
        process.setProgram(kSnapid);
        process.setArguments(QStringList{"emulate", "ur3", "--rtde", "0", "--secondary", "0", "--dashboard", "0",
                                         "--urcap", "0", "--powered-on", "--time-scale", timeScale} +
                             faults);
        process.setStandardErrorFile(log.fileName()); // never a full pipe, however long the run
        process.start();
        if (!process.waitForStarted(5000)) return false;
        QString out;
        while (!out.contains("ready")) {
            if (!process.waitForReadyRead(10000)) return false;
            out += QString::fromUtf8(process.readAllStandardOutput());
        }
        const QRegularExpression line(R"(^\s*(?:UR3|FT300) (RTDE|secondary|dashboard|URCap)\b.*:(\d+) \(loopback only\))",
                                      QRegularExpression::MultilineOption);
        for (auto it = line.globalMatch(out); it.hasNext();) {
            const auto m = it.next();
            ports[m.captured(1)] = m.captured(2).toInt();
        }
        const auto pty = QRegularExpression(R"(FT300 serial \(Modbus RTU\) (\S+))").match(out);
        if (pty.hasMatch()) serialPty = pty.captured(1);
        return ports.size() == 4;
    }
    ~Emulator() {
        process.terminate();
        if (!process.waitForFinished(5000)) process.kill();
    }
    QString dashboard(const QString& command) const {
        QTcpSocket socket;
        socket.connectToHost("127.0.0.1", static_cast<quint16>(ports["dashboard"]));
        if (!socket.waitForConnected(2000)) return {};
        auto readLine = [&] {
            while (!socket.canReadLine())
                if (!socket.waitForReadyRead(2000)) return QString();
            return QString::fromUtf8(socket.readLine()).trimmed();
        };
        readLine();
        socket.write((command + "\n").toUtf8());
        return readLine();
    }
    QString logText() const {
        QFile f(log.fileName());
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    }
    /// From the emulator's log: the `nth` line that starts with `onset` (an injected fault; a rate
    /// detector's onset is its N-th bad frame) to the first line starting with `stop` after it
    /// (the stopl its controller ran, or a program it refused), in ms; every such line is stamped
    /// on the machine's monotonic clock.
    std::optional<double> onsetToStop_ms(const QString& onset = "injected fault: ", int nth = 1,
                                         const QString& stop = "stopl") const {
        const QString text = logText();
        const QString stamp = R"([^\n]*\(monotonic ([0-9.]+) s\))";
        QRegularExpressionMatch fault;
        auto faults = QRegularExpression(QRegularExpression::escape(onset) + stamp).globalMatch(text);
        for (int i = 0; i < nth; ++i) {
            if (!faults.hasNext()) return std::nullopt;
            fault = faults.next();
        }
        const double onset_s = fault.captured(1).toDouble();
        for (auto it = QRegularExpression(QRegularExpression::escape(stop) + stamp).globalMatch(text, fault.capturedEnd());
             it.hasNext();) {
            const double t = it.next().captured(1).toDouble();
            if (t >= onset_s) return (t - onset_s) * 1000.0;
        }
        return std::nullopt;
    }
};

enum class SensorLinkKind { Urcap, Serial };

/// The emulated cell's description: the virtual cell's abort limits (its contact is the virtual
/// cell's, safety.md), the given watchdog, the sensor over the URCap stream or the serial pty.
inline QString writeCell(const QTemporaryDir& dir, const Emulator& e, double watchdog_ms,
                         SensorLinkKind link = SensorLinkKind::Urcap) {
    const QJsonObject sensor = link == SensorLinkKind::Urcap
                                   ? QJsonObject{{"link", "urcap"}, {"port", e.ports["URCap"]}}
                                   : QJsonObject{{"link", "serial"}, {"serialPort", e.serialPty}};
    const QJsonObject cell{{"format", "snapid-cell"},
                           {"version", 1},
                           {"kind", "ur3"},
                           {"name", "emulated"},
                           {"robot", QJsonObject{{"host", "127.0.0.1"},
                                                 {"rtdePort", e.ports["RTDE"]},
                                                 {"secondaryPort", e.ports["secondary"]},
                                                 {"dashboardPort", e.ports["dashboard"]}}},
                           {"sensor", sensor},
                           {"safety", QJsonObject{{"abortForce_N", 200}, {"abortTorque_Nm", 8},
                                                  {"watchdogTimeout_ms", watchdog_ms}}}};
    const QString path = dir.filePath("cell.json");
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(QJsonDocument(cell).toJson());
    return path;
}

struct Result {
    int exitCode = -1;
    QString out, err;
};

inline Result run(const QStringList& args, int timeout_ms = 120000) {
    QProcess p;
    p.start(kSnapid, args);
    p.closeWriteChannel();
    Result r;
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished();
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/// id -> "state outcome" of a dataset folder.
inline QMap<QString, QString> trialsOf(const QString& folder) {
    QFile f(folder + "/dataset.json");
    if (!f.open(QIODevice::ReadOnly)) return {};
    QMap<QString, QString> out;
    for (const auto& t : QJsonDocument::fromJson(f.readAll()).object()["trials"].toArray()) {
        const QJsonObject o = t.toObject();
        out[o["id"].toString()] = QString::number(o["state"].toInt()) + " " + o["outcome"].toString();
    }
    return out;
}

} // namespace snapid::tests
