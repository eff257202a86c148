#include "ui/gl/coloured_renderer.hpp"

#include <QDebug>
#include <QOpenGLContext>

#include <cstddef>

namespace sins::ui {
namespace {

// Qt defines lowp/mediump/highp away on desktop GL, so the same text is valid GLSL 1.10 and ES.
constexpr const char* kVertexShader = R"(
attribute highp vec3 position;
attribute lowp vec3 colour;
uniform highp mat4 mvp;
uniform mediump float point_size;
varying lowp vec3 v_colour;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  gl_PointSize = point_size;
  v_colour = colour;
}
)";

constexpr const char* kFragmentShader = R"(
varying lowp vec3 v_colour;
void main() {
  gl_FragColor = vec4(v_colour, 1.0);
}
)";

constexpr GLenum kProgramPointSize = 0x8642;  // GL_VERTEX_PROGRAM_POINT_SIZE (desktop only)

}  // namespace

void addLine(std::vector<ColouredVertex>& out, const QVector3D& a, const QVector3D& b,
             const QVector3D& colour) {
  out.push_back({a.x(), a.y(), a.z(), colour.x(), colour.y(), colour.z()});
  out.push_back({b.x(), b.y(), b.z(), colour.x(), colour.y(), colour.z()});
}

void addTriangle(std::vector<ColouredVertex>& out, const QVector3D& a, const QVector3D& b,
                 const QVector3D& c, const QVector3D& colour) {
  for (const QVector3D& p : {a, b, c})
    out.push_back({p.x(), p.y(), p.z(), colour.x(), colour.y(), colour.z()});
}

void addArrow(std::vector<ColouredVertex>& lines, std::vector<ColouredVertex>& triangles,
              const QVector3D& from, const QVector3D& to, const QVector3D& colour) {
  const QVector3D d = to - from;
  const float length = d.length();
  if (length <= 0.0f)
    return;
  const QVector3D u = d / length;
  const QVector3D helper = std::abs(u.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0);
  const QVector3D s = QVector3D::crossProduct(u, helper).normalized();
  const QVector3D t = QVector3D::crossProduct(u, s);
  const float head = 0.18f * length;
  const QVector3D base = to - head * u;
  addLine(lines, from, base, colour);
  const float r = 0.4f * head;
  const QVector3D ring[4] = {base + r * s, base + r * t, base - r * s, base - r * t};
  for (int i = 0; i < 4; ++i) {
    const float shade = 0.75f + 0.25f * float(i % 2);
    addTriangle(triangles, ring[i], ring[(i + 1) % 4], to, colour * shade);
    addTriangle(triangles, ring[i], ring[(i + 1) % 4], base, colour * 0.6f);
  }
}

bool ColouredRenderer::initialize() {
  initializeOpenGLFunctions();
  if (!program_.addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) ||
      !program_.addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) ||
      !program_.link()) {
    qWarning() << "ColouredRenderer: shader failed:" << program_.log();
    valid_ = false;
    return false;
  }
  position_location_ = program_.attributeLocation("position");
  colour_location_ = program_.attributeLocation("colour");
  mvp_location_ = program_.uniformLocation("mvp");
  point_size_location_ = program_.uniformLocation("point_size");
  scratch_.create();
  scratch_.setUsagePattern(QOpenGLBuffer::StreamDraw);
  if (!QOpenGLContext::currentContext()->isOpenGLES())
    glEnable(kProgramPointSize);
  valid_ = true;
  return true;
}

void ColouredRenderer::bindAttributes() {
  program_.enableAttributeArray(position_location_);
  program_.enableAttributeArray(colour_location_);
  program_.setAttributeBuffer(position_location_, GL_FLOAT, offsetof(ColouredVertex, x), 3,
                              sizeof(ColouredVertex));
  program_.setAttributeBuffer(colour_location_, GL_FLOAT, offsetof(ColouredVertex, r), 3,
                              sizeof(ColouredVertex));
}

void ColouredRenderer::draw(GLenum mode, const std::vector<ColouredVertex>& vertices,
                            const QMatrix4x4& mvp, float point_size) {
  if (!valid_ || vertices.empty())
    return;
  scratch_.bind();
  scratch_.allocate(vertices.data(), int(vertices.size() * sizeof(ColouredVertex)));
  drawBuffer(scratch_, mode, 0, int(vertices.size()), mvp, point_size);
  scratch_.release();
}

void ColouredRenderer::drawBuffer(QOpenGLBuffer& buffer, GLenum mode, int first, int count,
                                  const QMatrix4x4& mvp, float point_size) {
  if (!valid_ || count <= 0)
    return;
  program_.bind();
  buffer.bind();
  bindAttributes();
  program_.setUniformValue(mvp_location_, mvp);
  program_.setUniformValue(point_size_location_, point_size);
  glDrawArrays(mode, first, count);
  program_.disableAttributeArray(position_location_);
  program_.disableAttributeArray(colour_location_);
  buffer.release();
  program_.release();
}

}  // namespace sins::ui
