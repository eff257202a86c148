#pragma once
// Draws coloured points, lines and triangles with one tiny shader written for GLSL 1.10 /
// GLSL ES 1.00, so it runs on an OpenGL 2.1 compatibility context, on ES2, and on Mesa llvmpipe
// under Xvfb. Needs a current context for every call.
#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QVector3D>

#include <vector>

namespace sins::ui {

struct ColouredVertex {
  float x, y, z;
  float r, g, b;
};

/// Appends line segments / triangles to a vertex list (helpers for building scenes).
void addLine(std::vector<ColouredVertex>& out, const QVector3D& a, const QVector3D& b,
             const QVector3D& colour);
void addTriangle(std::vector<ColouredVertex>& out, const QVector3D& a, const QVector3D& b,
                 const QVector3D& c, const QVector3D& colour);
/// An arrow from `from` to `to` made of a shaft line and a four-sided head of triangles.
void addArrow(std::vector<ColouredVertex>& lines, std::vector<ColouredVertex>& triangles,
              const QVector3D& from, const QVector3D& to, const QVector3D& colour);

class ColouredRenderer : protected QOpenGLFunctions {
 public:
  /// Compiles the shader; returns false (and logs why) if the context cannot run it.
  bool initialize();
  bool isValid() const { return valid_; }

  /// Streams `vertices` into a scratch buffer and draws them (for small, changing geometry).
  void draw(GLenum mode, const std::vector<ColouredVertex>& vertices, const QMatrix4x4& mvp,
            float point_size = 1.0f);
  /// Draws `count` vertices from `first` of a buffer the caller filled with ColouredVertex.
  void drawBuffer(QOpenGLBuffer& buffer, GLenum mode, int first, int count, const QMatrix4x4& mvp,
                  float point_size = 1.0f);

 private:
  void bindAttributes();
  QOpenGLShaderProgram program_;
  QOpenGLBuffer scratch_{QOpenGLBuffer::VertexBuffer};
  int position_location_ = -1;
  int colour_location_ = -1;
  int mvp_location_ = -1;
  int point_size_location_ = -1;
  bool valid_ = false;
};

}  // namespace sins::ui
