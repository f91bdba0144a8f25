// SPDX-License-Identifier: Apache-2.0
// Draws a SceneFrame with OpenGL 3.3 core into the bound framebuffer: Phong-shaded meshes
// uploaded once, lines, and the text overlays as textures. Used on the render thread with its
// context current; it owns every GL object it makes and frees them in release().
#pragma once

#include "partviewer/SceneFrame.h"

#include <QHash>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>

#include <memory>

namespace snapid::widgets::partviewer {

class SceneRenderer : protected QOpenGLExtraFunctions {
public:
    SceneRenderer() = default;
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;
    ~SceneRenderer() = default; // call release() with the context current first

    /// Compiles the shaders in the current context. Returns the reason when the context cannot
    /// be used (older than 3.3 core, a shader that does not compile), else an empty string.
    QString initialize();
    /// Draws `frame` into the bound framebuffer of frame.pixelSize().
    void render(const SceneFrame& frame);
    /// Frees every GL object (the context must be current).
    void release();

    /// Distinct meshes on the GPU (each uploaded once).
    int uploadedMeshCount() const { return static_cast<int>(_gpuMeshes.size()); }

private:
    struct GpuMesh {
        std::weak_ptr<const TriangleMesh> source; // an expired source frees the entry
        std::unique_ptr<QOpenGLVertexArrayObject> vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
    };
    struct LabelTexture {
        GLuint id = 0;
        QString key;
        QSizeF logicalSize;
    };
    GpuMesh* gpuMesh(const std::shared_ptr<const TriangleMesh>& mesh);
    void destroy(GpuMesh* mesh);
    void dropExpiredMeshes();
    void drawItem(const DrawItem& item, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);
    void drawLines(const LineBatch& lines, const Eigen::Matrix4f& viewProjection);
    void drawLabels(const SceneFrame& frame);
    void upload(LabelTexture& texture, const FrameLabel& label);
    void drawLabel(const SceneFrame& frame, const LabelTexture& texture, QPointF topLeft);

    std::unique_ptr<QOpenGLShaderProgram> _meshProgram, _lineProgram, _labelProgram;
    QOpenGLVertexArrayObject _labelVao, _lineVao;
    QOpenGLBuffer _labelQuad{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer _lineBuffer{QOpenGLBuffer::VertexBuffer};
    LabelTexture _forceTexture, _legendTexture;
    bool _labelsWarm = false; // the label pass ran once (llvmpipe compiles its shader variant then)
    QHash<const TriangleMesh*, GpuMesh*> _gpuMeshes;
};

} // namespace snapid::widgets::partviewer
