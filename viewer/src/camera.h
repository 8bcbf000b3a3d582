// The orbit camera of the viewer (see viewer.h for its conventions) and the ray/pixel
// mapping that clicking and the tests rely on.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace viewer {

class Camera {
 public:
  /// Frames the box [lo, hi]: target at its centre, eye on +z, yaw = pitch = 0.
  void fit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  void orbit(double yawDegrees, double pitchDegrees);
  void zoom(double factor);  ///< distance *= factor
  /// Moves the target by a screen-space offset in pixels of a viewport `viewportHeight` high.
  void pan(double dxPixels, double dyPixels, double viewportHeight);

  /// The viewport in window pixels (origin top left): x0, y0, width, height.
  void setViewport(double x0, double y0, double width, double height);

  Eigen::Vector3d eye() const;
  Eigen::Vector3d target() const { return target_; }
  Eigen::Matrix3d rotation() const;  ///< columns: camera right, up, backward (world)
  Eigen::Matrix4f viewMatrix() const;
  Eigen::Matrix4f projectionMatrix() const;

  /// World ray through window pixel (x, y): origin at the eye, unit direction.
  void ray(double x, double y, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const;
  /// Window pixel of a world point; false when it is behind the eye.
  bool project(const Eigen::Vector3d& p, double& x, double& y) const;
  /// World length of one pixel at the depth of point p.
  double pixelSize(const Eigen::Vector3d& p) const;

  double radius() const { return radius_; }

 private:
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double distance_ = 10, radius_ = 1;
  double yaw_ = 0, pitch_ = 0;
  double vx_ = 0, vy_ = 0, vw_ = 1, vh_ = 1;
};

}  // namespace viewer
