// SPDX-License-Identifier: Apache-2.0
// The message log's dock: every message of the Studio with its time and level.
#include "ViewDocks.h"

#include "MessageLog.h"

#include <QCoreApplication>
#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QScrollBar>

namespace snapid::studio {

namespace {
class MessageLogDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::MessageLogDock)

public:
    MessageLogDock(MessageLog& log, QWidget* parent) : ViewDock(QStringLiteral("messageLog"), parent) {
        _text = new QPlainTextEdit(this);
        _text->setObjectName(QStringLiteral("messageLogText"));
        _text->setReadOnly(true);
        _text->setMaximumBlockCount(MessageLog::kMaxEntries);
        _text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        // Follows the newest line until the user scrolls up, and again once they scroll to the end;
        // a resize (which changes the scroll range) keeps following.
        QScrollBar* bar = _text->verticalScrollBar();
        connect(bar, &QScrollBar::actionTriggered, this,
                [this, bar] { _following = bar->sliderPosition() >= bar->maximum(); });
        connect(bar, &QScrollBar::rangeChanged, this, [this, bar](int, int maximum) {
            if (_following) bar->setValue(maximum);
        });
        for (const LogEntry& entry : log.entries()) append(entry);
        connect(&log, &MessageLog::entryAdded, this, [this](const LogEntry& entry) { append(entry); });
        setView(_text);
        retranslateUi();
    }
    void retranslateUi() override { setWindowTitle(tr("Messages")); }

private:
    void append(const LogEntry& entry) {
        const QString line = MessageLog::format(entry).toHtmlEscaped();
        const char* colour = entry.level == QtWarningMsg                                    ? "#a05a00"
                             : entry.level == QtCriticalMsg || entry.level == QtFatalMsg ? "#c00000"
                                                                                         : nullptr;
        if (colour)
            _text->appendHtml(QStringLiteral("<span style=\"color:%1\">%2</span>").arg(QLatin1String(colour), line));
        else
            _text->appendHtml(QStringLiteral("<span>%1</span>").arg(line));
        if (_following) _text->verticalScrollBar()->setValue(_text->verticalScrollBar()->maximum());
    }
    QPlainTextEdit* _text = nullptr;
    bool _following = true;
};
} // namespace

ViewDock* createMessageLogDock(MessageLog& log, QWidget* parent) { return new MessageLogDock(log, parent); }

} // namespace snapid::studio
