// SPDX-License-Identifier: Apache-2.0
// What a camera view opens: a device index, a stream URL or a video file, read from one text field.
#pragma once

#include <QString>

namespace snapid::widgets {

struct CameraSourceSpec {
    enum class Kind { None, Device, Stream, File };
    Kind kind = Kind::None;
    int deviceIndex = 0;  ///< Kind::Device
    QString location;     ///< the URL (Stream) or the absolute file path (File)

    bool isValid() const { return kind != Kind::None; }
    /// "camera device 0", "stream rtsp://host/x", "video file /x/y.avi": how errors name it.
    QString description() const;
    /// The text the source field shows for it ("0", the URL, the path).
    QString text() const;

    /// "0".."99" is a device index, "scheme://..." a stream URL, anything else a file path
    /// (relative paths are made absolute). Blank text gives Kind::None.
    static CameraSourceSpec parse(const QString& text);
    static CameraSourceSpec device(int index);
    static CameraSourceSpec file(const QString& path);
};

} // namespace snapid::widgets
