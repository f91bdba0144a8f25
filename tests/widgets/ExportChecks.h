// SPDX-License-Identifier: Apache-2.0
// Checks shared by the views' export tests (header-only: each GUI suite includes it).
#pragma once

#include <QByteArray>
#include <QFile>
#include <QFileInfo>
#include <QString>

#include <functional>

namespace snapid::testing {

/// An export replaces its file whole (QSaveFile): a reader that opened the previous file before
/// the export still reads all of it, never a truncated or half-written one, and the new file is
/// there with more than `minBytes` bytes. Empty on success, else what went wrong.
inline QString checkExportReplacesWhole(const QString& path, const std::function<bool(const QString&)>& exportTo,
                                        qint64 minBytes = 100) {
    const QByteArray previous("the previous export\n");
    QFile old(path);
    if (!old.open(QIODevice::WriteOnly | QIODevice::Truncate) || old.write(previous) != previous.size())
        return QStringLiteral("%1: cannot write the previous file").arg(path);
    old.close();
    QFile reader(path);
    if (!reader.open(QIODevice::ReadOnly)) return QStringLiteral("%1: cannot open the previous file").arg(path);
    if (!exportTo(path)) return QStringLiteral("%1: the export failed").arg(path);
    const QByteArray seen = reader.readAll();
    if (seen != previous) return QStringLiteral("%1: a reader of the previous file read \"%2\"").arg(path, QString::fromUtf8(seen));
    const qint64 size = QFileInfo(path).size();
    if (size <= minBytes) return QStringLiteral("%1: the new file has %2 bytes").arg(path).arg(size);
    return {};
}

} // namespace snapid::testing
