#include "camera.h"

#include <algorithm>
#include <cmath>

#include "viewer/viewer.h"

namespace viewer {
namespace {
constexpr double kPi = 3.14159265358979323846;
double radians(double d) { return d * kPi / 180.0; }
double tanHalfFov() { return std::tan(radians(kFovYDegrees) / 2); }
}  // namespace

void Camera::fit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  target_ = (lo + hi) / 2;
  radius_ = std::max((hi - lo).norm() / 2, 1e-6);
  distance_ = radius_ / std::sin(radians(kFovYDegrees) / 2);
  yaw_ = pitch_ = 0;
}

void Camera::orbit(double yawDegrees, double pitchDegrees) {
  yaw_ += yawDegrees;
  pitch_ = std::clamp(pitch_ + pitchDegrees, -89.9, 89.9);
}

void Camera::zoom(double factor) {
  if (factor > 0 && std::isfinite(factor)) distance_ = std::max(distance_ * factor, radius_ * 1e-3);
}

void Camera::pan(double dxPixels, double dyPixels, double viewportHeight) {
  const double s = 2 * distance_ * tanHalfFov() / std::max(viewportHeight, 1.0);
  const Eigen::Matrix3d r = rotation();
  target_ += -r.col(0) * dxPixels * s + r.col(1) * dyPixels * s;
}

void Camera::setViewport(double x0, double y0, double width, double height) {
  vx_ = x0;
  vy_ = y0;
  vw_ = std::max(width, 1.0);
  vh_ = std::max(height, 1.0);
}

Eigen::Matrix3d Camera::rotation() const {
  // Yaw about world +y, then pitch about the camera's right axis. At yaw = pitch = 0 the camera
  // looks down -z with +y up.
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(radians(yaw_), Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(-radians(pitch_), Eigen::Vector3d::UnitX()).matrix();
  return yaw * pitch;
}

Eigen::Vector3d Camera::eye() const { return target_ + rotation().col(2) * distance_; }

Eigen::Matrix4f Camera::viewMatrix() const {
  const Eigen::Matrix3d r = rotation();
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<3, 3>(0, 0) = r.transpose();
  v.block<3, 1>(0, 3) = -r.transpose() * eye();
  return v.cast<float>();
}

Eigen::Matrix4f Camera::projectionMatrix() const {
  const double aspect = vw_ / vh_;
  const double n = std::max(distance_ - 4 * radius_, distance_ * 1e-3);
  const double f = distance_ + 4 * radius_;
  const double t = tanHalfFov();
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 1 / (aspect * t);
  p(1, 1) = 1 / t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p.cast<float>();
}

void Camera::ray(double x, double y, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const {
  const double ndcX = 2 * (x - vx_) / vw_ - 1;
  const double ndcY = 1 - 2 * (y - vy_) / vh_;
  const double t = tanHalfFov();
  const Eigen::Vector3d local(ndcX * t * vw_ / vh_, ndcY * t, -1);
  origin = eye();
  direction = (rotation() * local).normalized();
}

bool Camera::project(const Eigen::Vector3d& p, double& x, double& y) const {
  const Eigen::Vector3d local = rotation().transpose() * (p - eye());
  if (local.z() >= 0) return false;
  const double t = tanHalfFov();
  const double ndcX = local.x() / (-local.z() * t * vw_ / vh_);
  const double ndcY = local.y() / (-local.z() * t);
  x = vx_ + (ndcX + 1) / 2 * vw_;
  y = vy_ + (1 - ndcY) / 2 * vh_;
  return true;
}

double Camera::pixelSize(const Eigen::Vector3d& p) const {
  const double depth = -(rotation().transpose() * (p - eye())).z();
  return 2 * std::max(depth, 1e-9) * tanHalfFov() / vh_;
}

}  // namespace viewer
