// SPDX-License-Identifier: Apache-2.0
#include "RecentProjects.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace snapid::studio {

namespace {
const char* kRecentKey = "project/recent";
const char* kLastKey = "project/last";
} // namespace

QStringList RecentProjects::list() {
    QStringList existing;
    for (const QString& folder : QSettings().value(kRecentKey).toStringList())
        if (QFileInfo(folder).isDir()) existing << folder;
    return existing;
}

void RecentProjects::add(const QString& folder) {
    const QString absolute = QDir(folder).absolutePath();
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxEntries) recent.removeLast();
    settings.setValue(kRecentKey, recent);
    settings.setValue(kLastKey, absolute);
}

void RecentProjects::clear() {
    QSettings settings;
    settings.remove(kRecentKey);
}

QString RecentProjects::last() { return QSettings().value(kLastKey).toString(); }

} // namespace snapid::studio
