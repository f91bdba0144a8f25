// SPDX-License-Identifier: Apache-2.0
// The recently opened projects (QSettings "project/recent", newest first) and the last one.
#pragma once

#include <QString>
#include <QStringList>

namespace snapid::studio {

class RecentProjects {
public:
    static constexpr int kMaxEntries = 8;

    /// Newest first; folders that no longer exist are left out.
    static QStringList list();
    /// Puts `folder` first (and makes it the last project).
    static void add(const QString& folder);
    static void clear();
    /// The project to reopen at start (empty: none).
    static QString last();
};

} // namespace snapid::studio
