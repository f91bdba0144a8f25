// SPDX-License-Identifier: Apache-2.0
#include "MessageLog.h"

#include <QCoreApplication>
#include <QPointer>

#include <atomic>

namespace snapid::studio {

namespace {
std::atomic<MessageLog*> g_log{nullptr};
QtMessageHandler g_previous = nullptr;
} // namespace

MessageLog::MessageLog(QObject* parent) : QObject(parent) {
    qRegisterMetaType<snapid::studio::LogEntry>();
    g_log = this;
    _previous = qInstallMessageHandler(&MessageLog::handler);
    g_previous = _previous;
}

MessageLog::~MessageLog() {
    g_log = nullptr;
    qInstallMessageHandler(_previous);
}

void MessageLog::handler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (g_previous) g_previous(type, context, message);
    MessageLog* log = g_log.load();
    if (!log) return;
    LogEntry entry{QDateTime::currentDateTime(), type, QString::fromLatin1(context.category ? context.category : ""),
                   message};
    // From any thread: the entry is added on the log's own (GUI) thread.
    QMetaObject::invokeMethod(log, [log, entry] { log->add(entry); }, Qt::QueuedConnection);
}

void MessageLog::add(const LogEntry& entry) {
    _entries.append(entry);
    if (_entries.size() > kMaxEntries) _entries.remove(0, _entries.size() - kMaxEntries);
    emit entryAdded(entry);
}

QString MessageLog::levelName(QtMsgType level) {
    switch (level) {
    case QtDebugMsg: return tr("debug");
    case QtInfoMsg: return tr("info");
    case QtWarningMsg: return tr("warning");
    case QtCriticalMsg: return tr("critical");
    case QtFatalMsg: return tr("fatal");
    }
    return {};
}

QString MessageLog::format(const LogEntry& entry) {
    return QStringLiteral("%1  %2  %3")
        .arg(entry.time.toString(QStringLiteral("HH:mm:ss.zzz")), levelName(entry.level).leftJustified(8), entry.text);
}

} // namespace snapid::studio
