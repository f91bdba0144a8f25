// SPDX-License-Identifier: Apache-2.0
#include "partviewer/PartViewerGlView.h"

#include "partviewer/OffscreenRenderer.h"
#include "partviewer/OverlayLabels.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

namespace snapid::widgets::partviewer {

namespace {
const QColor kBackground(236, 239, 243);
} // namespace

PartViewerGlView::PartViewerGlView(const PartViewerScene* scene, const QSurfaceFormat& format, QWidget* parent)
    : QWidget(parent), _scene(scene), _renderer(std::make_unique<OffscreenRenderer>(format)) {
    setMinimumSize(200, 150);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent); // every pixel is the frame's
    connect(_renderer.get(), &OffscreenRenderer::failed, this, &PartViewerGlView::glFailed);
    connect(_renderer.get(), &OffscreenRenderer::frameRendered, this, [this](const QImage& image) {
        _inFlight = false;
        if (!image.isNull()) {
            _frame = image;
            ++_frames;
            update();
            emit frameShown();
        }
        submitIfDirty();
    });
}

PartViewerGlView::~PartViewerGlView() = default;

QSurfaceFormat PartViewerGlView::requestedFormat(int samples) {
    QSurfaceFormat f;
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setSamples(samples);
    return f;
}

int PartViewerGlView::uploadedMeshCount() const { return _renderer->uploadedMeshCount(); }
bool PartViewerGlView::ready() const { return _renderer->ready(); }
QString PartViewerGlView::rendererName() const { return _renderer->rendererName(); }
int PartViewerGlView::samples() const { return _renderer->samples(); }

Eigen::Matrix4d PartViewerGlView::projectionMatrix() const {
    const Bounds b = _scene->drawnBounds();
    const auto [nearPlane, farPlane] = _camera.clipRange(b.centre(), b.radius());
    const double aspect = height() > 0 ? double(width()) / double(height()) : 1.0;
    return _camera.projection(aspect, nearPlane, farPlane);
}

QPointF PartViewerGlView::project(const Eigen::Vector3d& point) const {
    const Eigen::Vector4d clip = projectionMatrix() * _camera.view() * point.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return QPointF((ndc.x() * 0.5 + 0.5) * width(), (0.5 - ndc.y() * 0.5) * height());
}

void PartViewerGlView::prepareLabel(FrameLabel& label, QString& sentKey, const QString& key,
                                    const std::function<QImage()>& draw) {
    label.key = key;
    if (key != sentKey) {
        label.image = draw();
        sentKey = key;
        ++_labelUploads;
    }
}

SceneFrame PartViewerGlView::makeFrame() {
    SceneFrame frame;
    const Eigen::Matrix4d viewD = _camera.view(), projectionD = projectionMatrix();
    frame.items = _scene->drawItems();
    frame.lines = _scene->lines();
    frame.view = viewD.cast<float>();
    frame.projection = projectionD.cast<float>();
    frame.logicalSize = size();
    frame.devicePixelRatio = devicePixelRatioF();
    frame.background = kBackground;

    // The labels' images are drawn here, by the raster engine, only when their text changes.
    const qreal dpr = frame.devicePixelRatio;
    const QString style = QStringLiteral("|%1|%2").arg(font().toString()).arg(dpr);
    prepareLabel(frame.legend, _legendKey, style, [&] {
        QImage legend = hookLegendImage(font(), dpr);
        _legendSize = legend.deviceIndependentSize();
        return legend;
    });
    if (_scene->toggles().hooks && !_scene->hookStates().empty())
        frame.legend.topLeft = hookLegendTopLeft(QSizeF(size()), _legendSize);
    const auto label = _scene->forceLabel();
    const QString forceText = tr("|F| = %1 N").arg(label ? label->magnitude_N : 0.0, 0, 'f', 1);
    if (label || _forceKey.isEmpty())
        prepareLabel(frame.force, _forceKey, forceText + style, [&] { return forceLabelImage(forceText, font(), dpr); });
    else
        frame.force.key = _forceKey;
    if (label) {
        const Eigen::Vector4d clip = projectionD * viewD * label->tip_m.homogeneous();
        if (clip.w() > 0.0) {
            const QPointF tip((clip.x() / clip.w() * 0.5 + 0.5) * width(), (0.5 - clip.y() / clip.w() * 0.5) * height());
            frame.force.topLeft = forceLabelTopLeft(tip);
        }
    }
    return frame;
}

void PartViewerGlView::scheduleFrame() {
    _dirty = true;
    if (_scheduled) return;
    _scheduled = true;
    QMetaObject::invokeMethod(this, [this] {
        _scheduled = false;
        submitIfDirty();
    }, Qt::QueuedConnection);
}

void PartViewerGlView::submitIfDirty() {
    // One frame in flight at a time: the view draws at the rate the renderer manages, and the GUI
    // thread only ever makes the newest frame.
    if (!_dirty || _inFlight || !isVisible() || size().isEmpty()) return;
    _dirty = false;
    _inFlight = true;
    _renderer->submit(makeFrame());
}

QImage PartViewerGlView::renderNow() {
    // The frame on screen already shows the current state when nothing changed since it was made:
    // a snapshot then costs the GUI thread no wait for the render thread.
    if (!_dirty && !_inFlight && !_frame.isNull() && _frame.deviceIndependentSize().toSize() == size()) return _frame;
    QImage image = _renderer->renderNow(makeFrame());
    if (!image.isNull()) {
        _frame = image;
        update();
    }
    return image;
}

void PartViewerGlView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (_frame.isNull()) {
        painter.fillRect(rect(), kBackground);
        return;
    }
    // While a resize waits for its frame, the last one is stretched to fit.
    if (_frame.deviceIndependentSize().toSize() == size()) painter.drawImage(QPoint(0, 0), _frame);
    else painter.drawImage(QRectF(rect()), _frame);
}

void PartViewerGlView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    scheduleFrame();
}

void PartViewerGlView::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    scheduleFrame();
}

void PartViewerGlView::changeEvent(QEvent* event) {
    // The legend's words and the labels' font: prepared again for the next frame.
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::FontChange) {
        _legendKey.clear();
        _forceKey.clear();
        scheduleFrame();
    }
    QWidget::changeEvent(event);
}

void PartViewerGlView::mousePressEvent(QMouseEvent* event) {
    _lastMouse = event->position().toPoint();
    event->accept();
}

void PartViewerGlView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint now = event->position().toPoint();
    const QPoint d = now - _lastMouse;
    _lastMouse = now;
    const bool pan = (event->buttons() & Qt::MiddleButton) ||
                     ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (pan) {
        _camera.pan(d.x(), d.y(), height());
    } else if (event->buttons() & Qt::LeftButton) {
        _camera.orbit(d.x(), d.y());
    } else {
        return;
    }
    emit cameraMovedByUser(pan);
    scheduleFrame();
}

void PartViewerGlView::wheelEvent(QWheelEvent* event) {
    _camera.zoom(event->angleDelta().y() / 120.0);
    emit cameraMovedByUser(false);
    scheduleFrame();
    event->accept();
}

} // namespace snapid::widgets::partviewer
