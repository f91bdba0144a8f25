// SPDX-License-Identifier: Apache-2.0
#include "partviewer/SceneRenderer.h"

#include <QCoreApplication>
#include <QOpenGLContext>

#include <cmath>

namespace snapid::widgets::partviewer {

namespace {

const char* kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vPosition;
void main() {
    vec4 p = uModelView * vec4(aPosition, 1.0);
    vPosition = p.xyz;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * p;
}
)";

// Phong with a headlight and a fixed key light (view space), two-sided so open meshes look right.
const char* kMeshFragmentShader = R"(#version 330 core
in vec3 vNormal;
in vec3 vPosition;
uniform vec4 uColor;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(-vPosition);
    if (dot(n, v) < 0.0) n = -n;
    vec3 key = normalize(vec3(-0.35, 0.75, 0.55));
    float diffuse = 0.55 * max(dot(n, v), 0.0) + 0.35 * max(dot(n, key), 0.0);
    vec3 r = reflect(-v, n);
    float specular = 0.22 * pow(max(dot(r, v), 0.0), 32.0);
    vec3 c = uColor.rgb * (0.25 + diffuse) + vec3(specular);
    fragColor = vec4(min(c, vec3(1.0)), uColor.a);
}
)";

const char* kLineVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
void main() { gl_Position = uViewProjection * vec4(aPosition, 1.0); }
)";

const char* kLineFragmentShader = R"(#version 330 core
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

// Text overlays: a premultiplied texture on a quad given in normalised device coordinates.
const char* kLabelVertexShader = R"(#version 330 core
layout(location = 0) in vec2 aCorner;
uniform vec4 uRect; // left, top, right, bottom (NDC)
out vec2 vUv;
void main() {
    vUv = aCorner;
    gl_Position = vec4(mix(uRect.x, uRect.z, aCorner.x), mix(uRect.y, uRect.w, aCorner.y), 0.0, 1.0);
}
)";

const char* kLabelFragmentShader = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uTexture;
out vec4 fragColor;
void main() { fragColor = texture(uTexture, vUv); }
)";

QMatrix4x4 toQt(const Eigen::Matrix4f& m) { return QMatrix4x4(m.data()).transposed(); } // Eigen is column-major

QMatrix3x3 toQt3(const Eigen::Matrix3f& m) {
    QMatrix3x3 q;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) q(r, c) = m(r, c);
    return q;
}

} // namespace

QString SceneRenderer::initialize() {
    initializeOpenGLFunctions();
    const auto* context = QOpenGLContext::currentContext();
    const QSurfaceFormat f = context->format();
    if (context->isOpenGLES() || f.version() < qMakePair(3, 3))
        return QCoreApplication::translate("snapid::widgets::partviewer::PartViewerGlView",
                                           "OpenGL %1.%2 is available; the 3-D view needs 3.3 (core profile).")
            .arg(f.majorVersion())
            .arg(f.minorVersion());
    _meshProgram = std::make_unique<QOpenGLShaderProgram>();
    _lineProgram = std::make_unique<QOpenGLShaderProgram>();
    _labelProgram = std::make_unique<QOpenGLShaderProgram>();
    const bool ok = _meshProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kMeshVertexShader) &&
                    _meshProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, kMeshFragmentShader) &&
                    _meshProgram->link() && _lineProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kLineVertexShader) &&
                    _lineProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, kLineFragmentShader) &&
                    _lineProgram->link() &&
                    _labelProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kLabelVertexShader) &&
                    _labelProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, kLabelFragmentShader) &&
                    _labelProgram->link();
    if (!ok)
        return QCoreApplication::translate("snapid::widgets::partviewer::PartViewerGlView",
                                           "The 3-D view's shaders do not compile here: %1")
            .arg(_meshProgram->log() + _lineProgram->log() + _labelProgram->log());
    const float corners[] = {0, 0, 1, 0, 0, 1, 1, 1}; // a triangle strip over the unit square
    _labelVao.create();
    _labelVao.bind();
    _labelQuad.create();
    _labelQuad.bind();
    _labelQuad.allocate(corners, sizeof(corners));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    _labelVao.release();
    _lineVao.create();
    _lineVao.bind();
    _lineBuffer.create();
    _lineBuffer.setUsagePattern(QOpenGLBuffer::StreamDraw);
    _lineBuffer.bind();
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    _lineVao.release();
    return {};
}

void SceneRenderer::release() {
    for (auto* mesh : std::as_const(_gpuMeshes)) destroy(mesh);
    _gpuMeshes.clear();
    _lineBuffer.destroy();
    _lineVao.destroy();
    for (auto* texture : {&_forceTexture, &_legendTexture}) {
        if (texture->id) glDeleteTextures(1, &texture->id);
        *texture = {};
    }
    _labelQuad.destroy();
    _labelVao.destroy();
    _labelsWarm = false;
    _meshProgram.reset();
    _lineProgram.reset();
    _labelProgram.reset();
}

void SceneRenderer::destroy(GpuMesh* mesh) {
    mesh->vertices.destroy();
    mesh->indices.destroy();
    delete mesh;
}

SceneRenderer::GpuMesh* SceneRenderer::gpuMesh(const std::shared_ptr<const TriangleMesh>& mesh) {
    if (!mesh || mesh->empty()) return nullptr;
    if (auto* existing = _gpuMeshes.value(mesh.get()); existing && !existing->source.expired()) return existing;
    if (auto* stale = _gpuMeshes.take(mesh.get())) destroy(stale); // the address was reused by a new mesh
    auto* g = new GpuMesh;
    g->source = mesh;
    g->vao = std::make_unique<QOpenGLVertexArrayObject>();
    g->vao->create();
    g->vao->bind();
    std::vector<float> interleaved;
    interleaved.reserve(mesh->positions.size() * 6);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
        const auto& p = mesh->positions[i];
        const auto& n = mesh->normals[i];
        interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    }
    g->vertices.create();
    g->vertices.bind();
    g->vertices.allocate(interleaved.data(), int(interleaved.size() * sizeof(float)));
    g->indices.create();
    g->indices.bind();
    g->indices.allocate(mesh->indices.data(), int(mesh->indices.size() * sizeof(std::uint32_t)));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    g->vao->release();
    g->indexCount = int(mesh->indices.size());
    _gpuMeshes.insert(mesh.get(), g);
    return g;
}

void SceneRenderer::dropExpiredMeshes() {
    for (auto it = _gpuMeshes.begin(); it != _gpuMeshes.end();) {
        if (it.value()->source.expired()) {
            destroy(it.value());
            it = _gpuMeshes.erase(it);
        } else {
            ++it;
        }
    }
}

void SceneRenderer::drawItem(const DrawItem& item, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
    GpuMesh* g = gpuMesh(item.mesh);
    if (!g) return;
    const Eigen::Matrix4f modelView = view * item.model;
    const Eigen::Matrix3f normalMatrix = modelView.topLeftCorner<3, 3>().inverse().transpose();
    _meshProgram->setUniformValue("uModelView", toQt(modelView));
    _meshProgram->setUniformValue("uProjection", toQt(projection));
    _meshProgram->setUniformValue("uNormalMatrix", toQt3(normalMatrix));
    _meshProgram->setUniformValue("uColor", QVector4D(item.rgba.x(), item.rgba.y(), item.rgba.z(), item.rgba.w()));
    g->vao->bind();
    glDrawElements(GL_TRIANGLES, g->indexCount, GL_UNSIGNED_INT, nullptr);
    g->vao->release();
}

void SceneRenderer::drawLines(const LineBatch& lines, const Eigen::Matrix4f& viewProjection) {
    if (lines.vertices.size() < 2) return;
    _lineProgram->bind();
    _lineProgram->setUniformValue("uViewProjection", toQt(viewProjection));
    _lineProgram->setUniformValue("uColor", QVector4D(lines.rgba.x(), lines.rgba.y(), lines.rgba.z(), lines.rgba.w()));
    _lineVao.bind();
    _lineBuffer.bind();
    _lineBuffer.allocate(lines.vertices.data(), int(lines.vertices.size() * sizeof(Eigen::Vector3f)));
    glDrawArrays(lines.strip ? GL_LINE_STRIP : GL_LINES, 0, GLsizei(lines.vertices.size()));
    _lineVao.release();
}

void SceneRenderer::render(const SceneFrame& frame) {
    const QSize pixels = frame.pixelSize();
    glViewport(0, 0, pixels.width(), pixels.height());
    glClearColor(frame.background.redF(), frame.background.greenF(), frame.background.blueF(), 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // The image is opaque: blending must not write the translucent items' alpha into it.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    for (const auto& lines : frame.lines) drawLines(lines, frame.projection * frame.view);

    _meshProgram->bind();
    for (const auto& item : frame.items)
        if (!item.onTop && item.rgba.w() >= 1.0f) drawItem(item, frame.view, frame.projection);
    // Translucent meshes over the opaque ones, without hiding each other.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const auto& item : frame.items)
        if (!item.onTop && item.rgba.w() < 1.0f) drawItem(item, frame.view, frame.projection);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // On-top items (the force arrow) stay visible inside the parts: fresh depth, drawn last.
    glClear(GL_DEPTH_BUFFER_BIT);
    for (const auto& item : frame.items)
        if (item.onTop) drawItem(item, frame.view, frame.projection);
    _meshProgram->release();
    dropExpiredMeshes();

    drawLabels(frame);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// The labels are textures drawn with the raster engine only when their text changes: QPainter on
// the GL context cost a 46-56 ms frame on llvmpipe the first time it drew them (docs/performance.md).
void SceneRenderer::drawLabels(const SceneFrame& frame) {
    upload(_forceTexture, frame.force);
    upload(_legendTexture, frame.legend);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied images
    _labelProgram->bind();
    _labelProgram->setUniformValue("uTexture", 0);
    glActiveTexture(GL_TEXTURE0);
    _labelVao.bind();
    if (!_labelsWarm) {
        // The first pass of the label shader costs llvmpipe a shader compile: pay it on the first
        // frame, off screen, not on the frame a trial first shows its force.
        const QSizeF size(frame.logicalSize);
        drawLabel(frame, _forceTexture, QPointF(-10.0 * size.width(), -10.0 * size.height()));
        _labelsWarm = true;
    }
    if (frame.force.topLeft) drawLabel(frame, _forceTexture, *frame.force.topLeft);
    if (frame.legend.topLeft) drawLabel(frame, _legendTexture, *frame.legend.topLeft);
    _labelVao.release();
    glBindTexture(GL_TEXTURE_2D, 0);
    _labelProgram->release();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

void SceneRenderer::upload(LabelTexture& texture, const FrameLabel& label) {
    if (label.image.isNull() || label.key == texture.key) return;
    const QImage& image = label.image;
    if (!texture.id) glGenTextures(1, &texture.id);
    glBindTexture(GL_TEXTURE_2D, texture.id);
    // Drawn pixel for pixel: nearest keeps the text as crisp as the raster engine drew it.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, int(image.bytesPerLine() / 4));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width(), image.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, image.constBits());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    texture.key = label.key;
    texture.logicalSize = image.deviceIndependentSize();
}

void SceneRenderer::drawLabel(const SceneFrame& frame, const LabelTexture& texture, QPointF topLeft) {
    const QSize pixels = frame.pixelSize();
    if (!texture.id || pixels.isEmpty()) return;
    // Whole device pixels, so each texel lands on one pixel.
    const qreal dpr = frame.devicePixelRatio;
    const QPointF device(std::round(topLeft.x() * dpr), std::round(topLeft.y() * dpr));
    const QSizeF deviceSize = texture.logicalSize * dpr;
    const double w = pixels.width(), h = pixels.height();
    const QVector4D rect(float(2.0 * device.x() / w - 1.0), float(1.0 - 2.0 * device.y() / h),
                         float(2.0 * (device.x() + std::round(deviceSize.width())) / w - 1.0),
                         float(1.0 - 2.0 * (device.y() + std::round(deviceSize.height())) / h));
    _labelProgram->setUniformValue("uRect", rect);
    glBindTexture(GL_TEXTURE_2D, texture.id);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

} // namespace snapid::widgets::partviewer
