// SPDX-License-Identifier: Apache-2.0
// The 3-D view of a PartViewerScene. It draws nothing with OpenGL itself: each change makes a
// SceneFrame that OffscreenRenderer draws with OpenGL 3.3 core on its own thread, and the view
// paints the image it gets back. So the window has no GL widget and the GUI thread never waits for
// the rasteriser or a GL swap (docs/performance.md, "What blocks the GUI thread").
#pragma once

#include "partviewer/OrbitCamera.h"
#include "partviewer/PartViewerScene.h"
#include "partviewer/SceneFrame.h"

#include <QImage>
#include <QPoint>
#include <QSurfaceFormat>
#include <QWidget>

#include <functional>
#include <memory>

namespace snapid::widgets::partviewer {

class OffscreenRenderer;

class PartViewerGlView final : public QWidget {
    Q_OBJECT
public:
    /// `scene` must outlive the view; the view draws it and never changes it. `format`: see
    /// requestedFormat().
    PartViewerGlView(const PartViewerScene* scene, const QSurfaceFormat& format, QWidget* parent = nullptr);
    ~PartViewerGlView() override;

    /// The format the view asks for: OpenGL 3.3 core, depth 24, `samples` x MSAA.
    static QSurfaceFormat requestedFormat(int samples);

    OrbitCamera& camera() { return _camera; }
    const OrbitCamera& camera() const { return _camera; }
    /// Where a base-frame point (m) lands in widget pixels with the current camera.
    QPointF project(const Eigen::Vector3d& point) const;

    /// Draws the scene again once the event loop runs (many calls in one pass make one frame;
    /// while a frame is being drawn, the next waits for it).
    void scheduleFrame();
    /// The current state as an image: the frame on screen when nothing changed since, else drawn
    /// now (waits for the render thread: for snapshots and tests, not for the live view). Null
    /// when OpenGL is unusable.
    QImage renderNow();

    /// Number of distinct meshes on the GPU (each uploaded once).
    int uploadedMeshCount() const;
    /// True once the render thread has a usable 3.3 core context and compiled shaders.
    bool ready() const;
    /// GL_RENDERER of the render thread (empty until ready()).
    QString rendererName() const;
    int samples() const;
    /// How many times a text overlay (force label, hook legend) was drawn into an image for
    /// upload as a texture: only when its text, font or pixel ratio changes, never per frame.
    int labelUploadCount() const { return _labelUploads; }
    /// Frames drawn by the render thread and shown so far.
    int frameCount() const { return _frames; }

signals:
    /// OpenGL turned out unusable at initialisation (old version, shader failure): the reason.
    void glFailed(const QString& reason);
    /// The user moved the camera (orbit, pan or zoom by mouse).
    void cameraMovedByUser(bool panned);
    /// A newly drawn frame is shown.
    void frameShown();

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void changeEvent(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    SceneFrame makeFrame();
    /// Fills `label` for this frame: a new image only when `key` differs from what was sent.
    void prepareLabel(FrameLabel& label, QString& sentKey, const QString& key, const std::function<QImage()>& draw);
    void submitIfDirty();
    Eigen::Matrix4d projectionMatrix() const;

    const PartViewerScene* _scene;
    OrbitCamera _camera;
    std::unique_ptr<OffscreenRenderer> _renderer;
    QImage _frame; // the last image the render thread drew
    QString _forceKey, _legendKey; // the label images the renderer holds
    QSizeF _legendSize;
    bool _scheduled = false; // a submit is queued for this event-loop pass
    bool _inFlight = false;  // a frame is being drawn
    bool _dirty = false;     // the scene changed since the frame in flight was made
    int _labelUploads = 0;
    int _frames = 0;
    QPoint _lastMouse;
};

} // namespace snapid::widgets::partviewer
