// SPDX-License-Identifier: Apache-2.0
#include "DockTitleAction.h"

#include <QAction>
#include <QChildEvent>
#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QTabBar>

namespace snapid::studio {

namespace {
QString escaped(QString title) { return title.replace(QLatin1Char('&'), QStringLiteral("&&")); }

void showTitle(QDockWidget& dock, const QString& title) { dock.toggleViewAction()->setText(escaped(title)); }

/// A title as QMainWindow sets it has a lone '&'; once escaped every '&' is doubled.
bool hasMnemonic(QString text) { return text.remove(QStringLiteral("&&")).contains(QLatin1Char('&')); }

/// On the window: every tab bar it makes for tabified docks. On a tab bar: before it paints, the
/// tabs QMainWindow has just (re)named get their '&' doubled (the next paint shows them).
class TabTitleGuard final : public QObject {
public:
    explicit TabTitleGuard(QMainWindow& window) : QObject(&window) {
        window.installEventFilter(this);
        for (auto* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) bar->installEventFilter(this);
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::ChildAdded) {
            if (auto* bar = qobject_cast<QTabBar*>(static_cast<QChildEvent*>(event)->child())) bar->installEventFilter(this);
        } else if (event->type() == QEvent::Paint) {
            if (auto* bar = qobject_cast<QTabBar*>(watched)) return escapeTabs(*bar);
        }
        return false;
    }

private:
    static bool escapeTabs(QTabBar& bar) {
        bool changed = false;
        for (int i = 0; i < bar.count(); ++i)
            if (hasMnemonic(bar.tabText(i))) {
                bar.setTabText(i, escaped(bar.tabText(i)));
                changed = true;
            }
        return changed; // setTabText repaints: this paint would show the old text
    }
};
} // namespace

void keepTitleAmpersands(QDockWidget& dock) {
    // windowTitleChanged comes after the dock's own update of the action: this text wins.
    QObject::connect(&dock, &QWidget::windowTitleChanged, &dock, [&dock](const QString& title) { showTitle(dock, title); });
    showTitle(dock, dock.windowTitle());
}

void keepTabAmpersands(QMainWindow& window) { new TabTitleGuard(window); }

} // namespace snapid::studio
