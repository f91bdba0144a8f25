// The emulated cell as separate processes for end-to-end tests: `snapid emulate ur3` on free ports,
// a cell description pointing at it, running `snapid` and reading a dataset's trial list.
#pragma once

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpSocket>
#include <QTemporaryDir>

namespace snapid::test {

inline const QString kSnapid = QStringLiteral(SNAPID_CLI);

struct Emulator {
    QProcess process;
    QMap<QString, int> ports; // "RTDE", "secondary", "dashboard", "URCap"

    /// `timeScale` 3 runs campaigns three times faster; the host then sees every duration shortened
    /// (its clocks are wall clocks), which leaves states and outcomes alone but not t_span.
    bool start(const QStringList& faults = {}, const QString& timeScale = "3") {
        process.setProgram(kSnapid);
        process.setArguments(QStringList{"emulate", "ur3", "--rtde", "0", "--secondary", "0", "--dashboard", "0",
                                         "--urcap", "0", "--powered-on", "--time-scale", timeScale} +
                             faults);
        process.setProcessChannelMode(QProcess::SeparateChannels);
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
};

inline QString writeCell(const QTemporaryDir& dir, const Emulator& e, int watchdogTimeout_ms = 250) {
    // The emulated cell is the virtual cell's physics: its stiffer contact needs the virtual
    // cell's abort limits (safety.md), as resources/cells/emulated.json documents. The emulator
    // and the collector are two processes sharing a loaded CI machine with other suites: the
    // sensor watchdog gets 250 ms here (its 100 ms default is tested in tst_cell_safety and the
    // driver suites), so a scheduling gap does not end a campaign this test is not about.
    const QJsonObject cell{{"format", "snapid-cell"},
                           {"version", 1},
                           {"kind", "ur3"},
                           {"name", "emulated"},
                           {"robot", QJsonObject{{"host", "127.0.0.1"},
                                                 {"rtdePort", e.ports["RTDE"]},
                                                 {"secondaryPort", e.ports["secondary"]},
                                                 {"dashboardPort", e.ports["dashboard"]}}},
                           {"sensor", QJsonObject{{"link", "urcap"}, {"port", e.ports["URCap"]}}},
                           {"safety", QJsonObject{{"abortForce_N", 200}, {"abortTorque_Nm", 8},
                                                  {"watchdogTimeout_ms", watchdogTimeout_ms}}}};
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

} // namespace snapid::test
