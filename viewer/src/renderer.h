// Draws the viewer's scene with OpenGL 3.3 core: the flat-shaded surface (optionally a heat map
// of one handle's weight, optionally with a wireframe), the handles as spheres, and axes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace viewer {

struct DrawOptions {
  bool heatmap = false;
  bool wireframe = false;
  bool axes = true;
};

class Renderer {
 public:
  ~Renderer();
  bool init(std::string& error);

  /// A new surface: positions #S*3 floats, triangles #F*3 indices into them.
  void setMesh(const std::vector<float>& positions, const std::vector<unsigned>& triangles);
  void updatePositions(const std::vector<float>& positions);
  /// Heat-map value per vertex (#S floats).
  void setScalars(const std::vector<float>& scalars);

  void beginFrame(int x, int y, int width, int height);
  void drawMesh(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj, const DrawOptions& o);
  void drawSphere(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                  const Eigen::Vector3f& center, float radius, const Eigen::Vector3f& color);
  void drawAxes(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                const Eigen::Vector3f& origin, float length);

 private:
  unsigned meshProgram_ = 0, lineProgram_ = 0;
  unsigned meshVao_ = 0, positionVbo_ = 0, scalarVbo_ = 0, indexVbo_ = 0;
  unsigned sphereVao_ = 0, sphereVbo_ = 0, sphereIbo_ = 0;
  unsigned lineVao_ = 0, lineVbo_ = 0;
  int indexCount_ = 0, sphereIndexCount_ = 0, vertexCount_ = 0;
};

}  // namespace viewer
