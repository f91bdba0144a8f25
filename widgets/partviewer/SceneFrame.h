// SPDX-License-Identifier: Apache-2.0
// One frame of the 3-D view as plain data: what to draw and from where, made on the GUI thread
// and handed to the render thread (meshes are shared and immutable, so nothing is copied deeply).
#pragma once

#include "partviewer/PartViewerScene.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QSize>
#include <QString>

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace snapid::widgets::partviewer {

/// A text overlay: an image drawn by the raster engine, uploaded as a texture only when its key
/// changes (the image is left null when the renderer already holds that key).
struct FrameLabel {
    QString key;
    QImage image;                 ///< premultiplied RGBA at the frame's pixel ratio, or null
    std::optional<QPointF> topLeft; ///< logical pixels; none: not shown in this frame
};

struct SceneFrame {
    std::vector<DrawItem> items;
    std::vector<LineBatch> lines;
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
    Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
    QSize logicalSize;          ///< the widget's size
    qreal devicePixelRatio = 1.0;
    QColor background;
    FrameLabel force, legend;

    QSize pixelSize() const { return (QSizeF(logicalSize) * devicePixelRatio).toSize(); }
};

} // namespace snapid::widgets::partviewer
