// SPDX-License-Identifier: Apache-2.0
#include "camera/CameraSourceSpec.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>

namespace snapid::widgets {

QString CameraSourceSpec::description() const {
    switch (kind) {
    case Kind::Device:
        return QCoreApplication::translate("CameraSourceSpec", "camera device %1").arg(deviceIndex);
    case Kind::Stream:
        return QCoreApplication::translate("CameraSourceSpec", "stream %1").arg(location);
    case Kind::File:
        return QCoreApplication::translate("CameraSourceSpec", "video file %1").arg(location);
    case Kind::None:
        break;
    }
    return QCoreApplication::translate("CameraSourceSpec", "no source");
}

QString CameraSourceSpec::text() const {
    switch (kind) {
    case Kind::Device: return QString::number(deviceIndex);
    case Kind::Stream:
    case Kind::File: return location;
    case Kind::None: break;
    }
    return {};
}

CameraSourceSpec CameraSourceSpec::parse(const QString& text) {
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty()) return {};
    // Two digits at most: a longer number is more likely a file called "2024".
    static const QRegularExpression deviceIndex(QStringLiteral("^\\d{1,2}$"));
    if (deviceIndex.match(trimmed).hasMatch()) return device(trimmed.toInt());
    static const QRegularExpression url(QStringLiteral("^[A-Za-z][A-Za-z0-9+.-]*://"));
    if (url.match(trimmed).hasMatch()) {
        if (trimmed.startsWith(QLatin1String("file://"), Qt::CaseInsensitive))
            return file(trimmed.mid(int(qstrlen("file://"))));
        CameraSourceSpec spec;
        spec.kind = Kind::Stream;
        spec.location = trimmed;
        return spec;
    }
    return file(trimmed);
}

CameraSourceSpec CameraSourceSpec::device(int index) {
    CameraSourceSpec spec;
    spec.kind = Kind::Device;
    spec.deviceIndex = index;
    return spec;
}

CameraSourceSpec CameraSourceSpec::file(const QString& path) {
    CameraSourceSpec spec;
    spec.kind = Kind::File;
    spec.location = QFileInfo(path).absoluteFilePath();
    return spec;
}

} // namespace snapid::widgets
