// The OpenGL 3.3 core view of a PartViewerScene: Phong-shaded meshes uploaded once, lines, labels.
#pragma once

#include "partviewer/OrbitCamera.h"
#include "partviewer/PartViewerScene.h"

#include <QHash>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QPoint>

#include <memory>

namespace snapid::widgets::partviewer {

class PartViewerGlView final : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    /// `scene` must outlive the view; the view draws it and never changes it.
    explicit PartViewerGlView(const PartViewerScene* scene, QWidget* parent = nullptr);
    ~PartViewerGlView() override;

    /// The format the view asks for: OpenGL 3.3 core, depth 24, `samples` x MSAA.
    static QSurfaceFormat requestedFormat(int samples);

    OrbitCamera& camera() { return _camera; }
    const OrbitCamera& camera() const { return _camera; }
    /// Where a base-frame point (m) lands in widget pixels with the current camera.
    QPointF project(const Eigen::Vector3d& point) const;
    /// Number of distinct meshes on the GPU (each uploaded once).
    int uploadedMeshCount() const { return static_cast<int>(_gpuMeshes.size()); }
    /// True once initializeGL ran with a usable 3.3 core context and compiled shaders.
    bool ready() const { return _ready; }
    /// How many times a text overlay (force label, hook legend) was drawn into a texture and
    /// uploaded: only when its text, font or pixel ratio changes, never per frame.
    int labelUploadCount() const { return _labelUploads; }
    /// Frames drawn so far (paintGL calls with a usable context).
    int frameCount() const { return _frames; }

signals:
    /// OpenGL turned out unusable at initialisation (old version, shader failure): the reason.
    void glFailed(const QString& reason);
    /// The user moved the camera (orbit, pan or zoom by mouse).
    void cameraMovedByUser(bool panned);

protected:
    void initializeGL() override;
    void paintGL() override;
    void changeEvent(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct GpuMesh {
        std::weak_ptr<const TriangleMesh> source; // an expired source frees the entry
        std::unique_ptr<QOpenGLVertexArrayObject> vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
    };
    /// A text overlay on the GPU: re-uploaded only when `key` (its text and pixel ratio) changes.
    struct LabelTexture {
        GLuint id = 0;
        QString key;
        QSizeF logicalSize;
    };
    GpuMesh* gpuMesh(const std::shared_ptr<const TriangleMesh>& mesh);
    void upload(LabelTexture& texture, const QString& key, const QImage& image);
    void drawLabel(const LabelTexture& texture, QPointF topLeft);
    void dropExpiredMeshes();
    void drawItem(const DrawItem& item, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);
    void drawLines(const LineBatch& lines, const Eigen::Matrix4f& viewProjection);
    void drawLabels(const Eigen::Matrix4d& viewProjection);
    Eigen::Matrix4d projectionMatrix() const;
    void releaseGl();

    const PartViewerScene* _scene;
    OrbitCamera _camera;
    // Recreated with every context (a dock floated out of the window gets a new one).
    std::unique_ptr<QOpenGLShaderProgram> _meshProgram;
    std::unique_ptr<QOpenGLShaderProgram> _lineProgram;
    std::unique_ptr<QOpenGLShaderProgram> _labelProgram;
    QOpenGLVertexArrayObject _labelVao;
    QOpenGLBuffer _labelQuad{QOpenGLBuffer::VertexBuffer};
    LabelTexture _forceTexture, _legendTexture;
    int _labelUploads = 0;
    int _frames = 0;
    bool _labelsWarm = false; // the label pass ran once (llvmpipe compiles its shader variant then)
    QOpenGLVertexArrayObject _lineVao;
    QOpenGLBuffer _lineBuffer{QOpenGLBuffer::VertexBuffer};
    QHash<const TriangleMesh*, GpuMesh*> _gpuMeshes;
    QMetaObject::Connection _contextConnection;
    QPoint _lastMouse;
    bool _ready = false;
};

} // namespace snapid::widgets::partviewer
