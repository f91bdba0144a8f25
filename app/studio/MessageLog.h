// SPDX-License-Identifier: Apache-2.0
// The Studio's message log: every qDebug/qInfo/qWarning/qCritical of any thread, with a timestamp
// and level, kept for the log dock (which shows them) and for tests.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QVector>

#include <QtGlobal>

namespace snapid::studio {

struct LogEntry {
    QDateTime time;
    QtMsgType level = QtInfoMsg;
    QString category;
    QString text;
};

/// Installs itself as the Qt message handler while it exists (the previous handler still runs,
/// so messages reach stderr too). Entries reach the GUI thread queued; the last kMaxEntries stay.
class MessageLog : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxEntries = 2000;

    explicit MessageLog(QObject* parent = nullptr);
    ~MessageLog() override;

    const QVector<LogEntry>& entries() const { return _entries; }
    /// "debug" | "info" | "warning" | "critical" | "fatal", translated.
    static QString levelName(QtMsgType level);
    /// One line: "12:34:56.789 warning  text".
    static QString format(const LogEntry& entry);

signals:
    void entryAdded(const snapid::studio::LogEntry& entry);

private:
    void add(const LogEntry& entry);
    static void handler(QtMsgType type, const QMessageLogContext& context, const QString& message);

    QVector<LogEntry> _entries;
    QtMessageHandler _previous = nullptr;
};

} // namespace snapid::studio

Q_DECLARE_METATYPE(snapid::studio::LogEntry)
