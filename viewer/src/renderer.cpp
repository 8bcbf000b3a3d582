#include "renderer.h"

#include <cmath>

#include "colormap.h"
#include "gl.h"

namespace viewer {
namespace {

// Flat shading from screen-space derivatives of the view-space position, lit by a headlight.
const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in float scalar;
uniform mat4 view;
uniform mat4 proj;
uniform mat4 model;
out vec3 viewPos;
out float weight;
void main() {
  vec4 p = view * model * vec4(position, 1.0);
  viewPos = p.xyz;
  weight = scalar;
  gl_Position = proj * p;
}
)";

const char* kMeshFragmentHead = R"(#version 330 core
in vec3 viewPos;
in float weight;
uniform vec3 baseColor;
uniform int heatmap;
uniform int flatColor;
out vec4 fragColor;
)";

const char* kMeshFragmentBody = R"(
void main() {
  if (flatColor == 1) { fragColor = vec4(baseColor, 1.0); return; }
  vec3 n = normalize(cross(dFdx(viewPos), dFdy(viewPos)));
  float diffuse = abs(dot(n, normalize(-viewPos)));
  if (heatmap == 1) {
    fragColor = vec4(heatColor(weight) * (0.7 + 0.3 * diffuse), 1.0);
  } else {
    fragColor = vec4(baseColor * (0.25 + 0.75 * diffuse), 1.0);
  }
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 view;
uniform mat4 proj;
out vec3 lineColor;
void main() { lineColor = color; gl_Position = proj * view * vec4(position, 1.0); }
)";

const char* kLineFragment = R"(#version 330 core
in vec3 lineColor;
out vec4 fragColor;
void main() { fragColor = vec4(lineColor, 1.0); }
)";

// Whether the shader or program `object` has its `status` (GL_COMPILE_STATUS, GL_LINK_STATUS) set,
// read with getStatus (glGetShaderiv, glGetProgramiv); if not, `error` is `failure` followed by
// its info log (getLog: glGetShaderInfoLog, glGetProgramInfoLog).
template <typename GetStatus, typename GetLog>
bool succeeded(unsigned object, GLenum status, GetStatus getStatus, GetLog getLog,
               const char* failure, std::string& error) {
  int ok = 0;
  getStatus(object, status, &ok);
  if (ok) return true;
  char log[2048];
  getLog(object, sizeof log, nullptr, log);
  error = failure + std::string(log);
  return false;
}

unsigned compile(GLenum type, const std::string& source, std::string& error) {
  const unsigned s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  if (!succeeded(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog,
                 "shader compilation failed: ", error)) {
    glDeleteShader(s);
    return 0;
  }
  return s;
}

unsigned link(const std::string& vs, const std::string& fs, std::string& error) {
  const unsigned v = compile(GL_VERTEX_SHADER, vs, error);
  if (!v) return 0;
  const unsigned f = compile(GL_FRAGMENT_SHADER, fs, error);
  if (!f) return 0;
  const unsigned p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  if (!succeeded(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog,
                 "shader link failed: ", error))
    return 0;
  return p;
}

void setMatrices(unsigned program, const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                 const Eigen::Matrix4f& model) {
  glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(glGetUniformLocation(program, "proj"), 1, GL_FALSE, proj.data());
  const int m = glGetUniformLocation(program, "model");
  if (m >= 0) glUniformMatrix4fv(m, 1, GL_FALSE, model.data());
}

}  // namespace

Renderer::~Renderer() {
  // The GL context may already be gone at exit; the driver frees everything with it.
}

bool Renderer::init(std::string& error) {
  meshProgram_ =
      link(kMeshVertex, std::string(kMeshFragmentHead) + kHeatColorGlsl + kMeshFragmentBody, error);
  if (!meshProgram_) return false;
  lineProgram_ = link(kLineVertex, kLineFragment, error);
  if (!lineProgram_) return false;

  glGenVertexArrays(1, &meshVao_);
  glGenBuffers(1, &positionVbo_);
  glGenBuffers(1, &scalarVbo_);
  glGenBuffers(1, &indexVbo_);
  glBindVertexArray(meshVao_);
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, scalarVbo_);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexVbo_);

  // A unit UV sphere for the handles.
  std::vector<float> sv;
  std::vector<unsigned> si;
  const int rings = 12, segments = 24;
  for (int r = 0; r <= rings; ++r) {
    const double phi = M_PI * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double theta = 2 * M_PI * s / segments;
      sv.push_back(float(std::sin(phi) * std::cos(theta)));
      sv.push_back(float(std::sin(phi) * std::sin(theta)));
      sv.push_back(float(std::cos(phi)));
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const unsigned a = r * (segments + 1) + s, b = a + segments + 1;
      si.insert(si.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  sphereIndexCount_ = static_cast<int>(si.size());
  glGenVertexArrays(1, &sphereVao_);
  glGenBuffers(1, &sphereVbo_);
  glGenBuffers(1, &sphereIbo_);
  glBindVertexArray(sphereVao_);
  glBindBuffer(GL_ARRAY_BUFFER, sphereVbo_);
  glBufferData(GL_ARRAY_BUFFER, sv.size() * sizeof(float), sv.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttrib1f(1, 0.0f);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphereIbo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, si.size() * sizeof(unsigned), si.data(), GL_STATIC_DRAW);

  glGenVertexArrays(1, &lineVao_);
  glGenBuffers(1, &lineVbo_);
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  return true;
}

void Renderer::setMesh(const std::vector<float>& positions,
                       const std::vector<unsigned>& triangles) {
  vertexCount_ = static_cast<int>(positions.size() / 3);
  indexCount_ = static_cast<int>(triangles.size());
  glBindVertexArray(meshVao_);
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glBufferData(GL_ARRAY_BUFFER, positions.size() * sizeof(float), positions.data(),
               GL_DYNAMIC_DRAW);
  std::vector<float> zeros(vertexCount_, 0.0f);
  glBindBuffer(GL_ARRAY_BUFFER, scalarVbo_);
  glBufferData(GL_ARRAY_BUFFER, zeros.size() * sizeof(float), zeros.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexVbo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, triangles.size() * sizeof(unsigned), triangles.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
}

void Renderer::updatePositions(const std::vector<float>& positions) {
  if (static_cast<int>(positions.size()) != vertexCount_ * 3) return;
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, positions.size() * sizeof(float), positions.data());
}

void Renderer::setScalars(const std::vector<float>& scalars) {
  if (static_cast<int>(scalars.size()) != vertexCount_) return;
  glBindBuffer(GL_ARRAY_BUFFER, scalarVbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, scalars.size() * sizeof(float), scalars.data());
}

void Renderer::beginFrame(int x, int y, int width, int height) {
  glViewport(x, y, width, height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

void Renderer::drawMesh(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                        const DrawOptions& o) {
  if (!indexCount_) return;
  glUseProgram(meshProgram_);
  setMatrices(meshProgram_, view, proj, Eigen::Matrix4f::Identity());
  glUniform3f(glGetUniformLocation(meshProgram_, "baseColor"), 0.55f, 0.62f, 0.72f);
  glUniform1i(glGetUniformLocation(meshProgram_, "heatmap"), o.heatmap ? 1 : 0);
  glUniform1i(glGetUniformLocation(meshProgram_, "flatColor"), 0);
  glBindVertexArray(meshVao_);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (o.wireframe) {
    glUniform1i(glGetUniformLocation(meshProgram_, "flatColor"), 1);
    glUniform3f(glGetUniformLocation(meshProgram_, "baseColor"), 0.1f, 0.1f, 0.12f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(0);
}

void Renderer::drawSphere(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                          const Eigen::Vector3f& center, float radius,
                          const Eigen::Vector3f& color) {
  glUseProgram(meshProgram_);
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) *= radius;
  model.block<3, 1>(0, 3) = center;
  setMatrices(meshProgram_, view, proj, model);
  glUniform3f(glGetUniformLocation(meshProgram_, "baseColor"), color.x(), color.y(), color.z());
  glUniform1i(glGetUniformLocation(meshProgram_, "heatmap"), 0);
  glUniform1i(glGetUniformLocation(meshProgram_, "flatColor"), 0);
  glBindVertexArray(sphereVao_);
  glDrawElements(GL_TRIANGLES, sphereIndexCount_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void Renderer::drawAxes(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                        const Eigen::Vector3f& o, float length) {
  const float l = length;
  const float data[] = {o.x(), o.y(),     o.z(), 0.8f,  0.3f,  0.3f,      o.x() + l, o.y(), o.z(),
                        0.8f,  0.3f,      0.3f,  o.x(), o.y(), o.z(),     0.3f,      0.7f,  0.3f,
                        o.x(), o.y() + l, o.z(), 0.3f,  0.7f,  0.3f,      o.x(),     o.y(), o.z(),
                        0.3f,  0.4f,      0.8f,  o.x(), o.y(), o.z() + l, 0.3f,      0.4f,  0.8f};
  glUseProgram(lineProgram_);
  setMatrices(lineProgram_, view, proj, Eigen::Matrix4f::Identity());
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_DYNAMIC_DRAW);
  glDrawArrays(GL_LINES, 0, 6);
  glBindVertexArray(0);
}

}  // namespace viewer
