// SPDX-License-Identifier: Apache-2.0
// Renders SceneFrames on a thread of its own into an offscreen framebuffer and hands back images.
// The window then holds no OpenGL widget, so Qt composes it with the raster engine and the GUI
// thread never waits for a software rasteriser (llvmpipe) to draw or for a GL swap.
#pragma once

#include "partviewer/SceneFrame.h"

#include <QImage>
#include <QObject>
#include <QSurfaceFormat>
#include <QThread>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

class QOffscreenSurface;
class QOpenGLContext;

namespace snapid::widgets::partviewer {

class OffscreenRenderer : public QObject {
    Q_OBJECT
public:
    /// `format`: OpenGL 3.3 core with its depth size; its samples become the framebuffer's MSAA.
    /// Create on the GUI thread (the offscreen surface must be made there).
    explicit OffscreenRenderer(const QSurfaceFormat& format, QObject* parent = nullptr);
    ~OffscreenRenderer() override;

    /// Queues `frame`; a frame still waiting is replaced (only the newest is drawn). frameRendered follows.
    void submit(SceneFrame frame);
    /// Draws `frame` now and waits for it (for snapshots and tests). Null when GL is unusable.
    QImage renderNow(SceneFrame frame);

    /// True once the context and shaders were set up on the render thread.
    bool ready() const { return _ready.load(); }
    /// GL_RENDERER of the render thread's context (empty until ready).
    QString rendererName() const;
    int samples() const { return _format.samples(); }
    int uploadedMeshCount() const { return _meshes.load(); }

signals:
    /// A submitted frame is drawn (queued to the GUI thread); null when it could not be.
    void frameRendered(const QImage& image);
    /// OpenGL turned out unusable on the render thread: the reason.
    void failed(const QString& reason);

private:
    class Worker;
    QSurfaceFormat _format;
    std::unique_ptr<QOffscreenSurface> _surface;
    QThread _thread;
    Worker* _worker = nullptr; // lives on _thread
    std::atomic<bool> _ready{false};
    std::atomic<int> _meshes{0};
    mutable std::mutex _mutex;
    std::optional<SceneFrame> _pending; // the newest submitted frame not drawn yet
    bool _scheduled = false;            // a drawPending call is queued on the render thread
    QString _renderer;
    friend class Worker;
};

} // namespace snapid::widgets::partviewer
