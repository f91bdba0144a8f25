// SPDX-License-Identifier: Apache-2.0
#include "partviewer/OffscreenRenderer.h"

#include "partviewer/SceneRenderer.h"

#include <QCoreApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>

namespace snapid::widgets::partviewer {

// Everything GL happens here, on the render thread: the context, the framebuffer, the renderer.
class OffscreenRenderer::Worker : public QObject {
public:
    explicit Worker(OffscreenRenderer* owner) : _owner(owner) {}

    /// Draws the newest pending frame, if any (queued by submit()).
    void drawPending() {
        std::optional<SceneFrame> frame;
        {
            std::lock_guard lock(_owner->_mutex);
            _owner->_scheduled = false;
            frame.swap(_owner->_pending);
        }
        if (!frame) return;
        // Always answered, a null image included, so the view never waits for a frame that failed.
        emit _owner->frameRendered(draw(*frame));
    }

    QImage draw(const SceneFrame& frame) {
        if (!ensureContext() || frame.pixelSize().isEmpty()) return {};
        _context->makeCurrent(_owner->_surface.get());
        if (!_fbo || _fbo->size() != frame.pixelSize()) {
            QOpenGLFramebufferObjectFormat f;
            f.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
            f.setSamples(_owner->_format.samples());
            _fbo = std::make_unique<QOpenGLFramebufferObject>(frame.pixelSize(), f);
        }
        _fbo->bind();
        _renderer.render(frame);
        QImage image = _fbo->toImage(); // resolves MSAA; waits for the rasteriser, here, not on the GUI thread
        _fbo->release();
        _owner->_meshes = _renderer.uploadedMeshCount();
        image.setDevicePixelRatio(frame.devicePixelRatio);
        return image;
    }

    void shutdown() {
        if (_context && _context->makeCurrent(_owner->_surface.get())) {
            _renderer.release();
            _fbo.reset();
            _context->doneCurrent();
        }
        _context.reset();
    }

private:
    bool ensureContext() {
        if (_context) return _usable;
        _context = std::make_unique<QOpenGLContext>();
        _context->setFormat(_owner->_format);
        QString reason;
        if (!_context->create() || !_context->makeCurrent(_owner->_surface.get())) {
            reason = QCoreApplication::translate("snapid::widgets::partviewer::PartViewerGlView",
                                                 "The 3-D view's render thread cannot use OpenGL on this display.");
        } else {
            reason = _renderer.initialize();
            if (const auto* name = _context->functions()->glGetString(GL_RENDERER)) {
                std::lock_guard lock(_owner->_mutex);
                _owner->_renderer = QString::fromLatin1(reinterpret_cast<const char*>(name));
            }
        }
        _usable = reason.isEmpty();
        _owner->_ready = _usable;
        if (!_usable) emit _owner->failed(reason);
        return _usable;
    }

    OffscreenRenderer* _owner;
    std::unique_ptr<QOpenGLContext> _context;
    std::unique_ptr<QOpenGLFramebufferObject> _fbo;
    SceneRenderer _renderer;
    bool _usable = false;
};

OffscreenRenderer::OffscreenRenderer(const QSurfaceFormat& format, QObject* parent)
    : QObject(parent), _format(format), _surface(std::make_unique<QOffscreenSurface>()) {
    _surface->setFormat(format);
    _surface->create();
    _thread.setObjectName("partviewer-render");
    _worker = new Worker(this);
    _worker->moveToThread(&_thread);
    connect(&_thread, &QThread::finished, _worker, &QObject::deleteLater);
    _thread.start();
}

OffscreenRenderer::~OffscreenRenderer() {
    QMetaObject::invokeMethod(_worker, [this] { _worker->shutdown(); }, Qt::BlockingQueuedConnection);
    _thread.quit();
    _thread.wait();
}

void OffscreenRenderer::submit(SceneFrame frame) {
    {
        std::lock_guard lock(_mutex);
        if (_pending) {
            // A label image is sent once per text: keep it when its frame is replaced unseen.
            for (auto [next, old] : {std::pair{&frame.force, &_pending->force}, std::pair{&frame.legend, &_pending->legend}})
                if (next->image.isNull() && next->key == old->key) next->image = old->image;
        }
        _pending = std::move(frame);
        if (_scheduled) return;
        _scheduled = true;
    }
    QMetaObject::invokeMethod(_worker, [this] { _worker->drawPending(); }, Qt::QueuedConnection);
}

QImage OffscreenRenderer::renderNow(SceneFrame frame) {
    QImage image;
    QMetaObject::invokeMethod(_worker, [&] { image = _worker->draw(frame); }, Qt::BlockingQueuedConnection);
    return image;
}

QString OffscreenRenderer::rendererName() const {
    std::lock_guard lock(_mutex);
    return _renderer;
}

} // namespace snapid::widgets::partviewer
