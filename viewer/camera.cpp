#include "camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace holo::view {
namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kMaxPitch = kPi / 2 - 1e-3f;  // straight down/up, kept off the pole
}  // namespace

void Camera::orbit(float dyaw, float dpitch) {
  yaw_ = std::remainder(yaw_ + dyaw, 2 * kPi);
  pitch_ = std::clamp(pitch_ + dpitch, -kMaxPitch, kMaxPitch);
}

void Camera::pan(float dx, float dy) {
  const Eigen::Matrix4f v = view();
  const Vec3 right = v.block<1, 3>(0, 0).transpose(), up = v.block<1, 3>(1, 0).transpose();
  const float h = 2 * distance_ * std::tan(fov_y_ / 2);
  target_ += (-dx * right + dy * up) * h;
}

void Camera::set_pose(float yaw, float pitch, float distance, const Vec3& target) {
  yaw_ = std::remainder(yaw, 2 * kPi);
  pitch_ = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  distance_ = std::clamp(distance, 0.05f, 1e4f);
  target_ = target;
}

void Camera::zoom(float factor) {
  distance_ = std::clamp(distance_ * factor, 0.05f, 1e4f);
}

void Camera::zoom_at(float factor, float nx, float ny, float aspect) {
  const float before = distance_;
  zoom(factor);
  const Eigen::Matrix4f v = view();
  const Vec3 right = v.block<1, 3>(0, 0).transpose(), up = v.block<1, 3>(1, 0).transpose();
  const float half_h = before * std::tan(fov_y_ / 2);  // half the view height at the target
  const Vec3 off = (nx * aspect * right + ny * up) * half_h;
  target_ += off * (1 - distance_ / before);
}

void Camera::fit(const Box3& box, float aspect) {
  if (!box.valid()) return;
  target_ = (box.min + box.max) / 2;
  scene_radius_ = std::max(0.5f * box.size().norm(), 0.01f);
  const float half = std::min(fov_y_, 2 * std::atan(std::tan(fov_y_ / 2) * aspect)) / 2;
  distance_ = 1.05f * scene_radius_ / std::sin(half);
}

void Camera::fit_between(const Box3& box, float w, float h, const float free[4],
                         const std::vector<Vec3>& corners) {
  const float x0 = free[0], y0 = free[1], x1 = free[2], y1 = free[3];
  if (!box.valid() || x1 - x0 < 1 || y1 - y0 < 1) return;
  const float aspect = (x1 - x0) / (y1 - y0), rows = h / (y1 - y0);
  fit(box, aspect);
  const Eigen::Matrix4f v = view();
  const Vec3 right = v.block<1, 3>(0, 0).transpose(), up = v.block<1, 3>(1, 0).transpose();
  if (ortho_) {
    // A map has no perspective: the box's own extent across and up the view
    // fits, not the sphere around it (a long room drawn small).
    std::vector<Vec3> pts = corners;
    if (pts.empty())
      for (int i = 0; i < 8; ++i)
        pts.emplace_back(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                         i & 4 ? box.max.z() : box.min.z());
    // About the points' own middle across and up the view (the box's centre
    // is not the turned room's).
    float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
    for (const Vec3& c : pts) {
      lo_x = std::min(lo_x, (c - target_).dot(right)),
      hi_x = std::max(hi_x, (c - target_).dot(right));
      lo_y = std::min(lo_y, (c - target_).dot(up)), hi_y = std::max(hi_y, (c - target_).dot(up));
    }
    target_ += (lo_x + hi_x) / 2 * right + (lo_y + hi_y) / 2 * up;
    const float ex = (hi_x - lo_x) / 2, ey = (hi_y - lo_y) / 2;
    distance_ = std::max(1.05f * std::max(ey, ex / aspect) / std::tan(fov_y_ / 2), 0.05f);
  }
  distance_ *= rows;  // the free rows are part of the view's height
  // The box's middle at the free rectangle's middle (normalised device x, y).
  const float nx = (x0 + x1) / w - 1, ny = 1 - (y0 + y1) / h;
  const float half_h = distance_ * std::tan(fov_y_ / 2);
  target_ -= (nx * (w / h) * right + ny * up) * half_h;
}

void Camera::set_preset(Preset p) {
  switch (p) {
    case Preset::kIso:
      yaw_ = kPi / 4, pitch_ = 0.6f;
      break;
    case Preset::kTop:
      yaw_ = 0, pitch_ = kMaxPitch;
      break;
    case Preset::kFront:
      yaw_ = 0, pitch_ = 0;
      break;
    case Preset::kSide:
      yaw_ = kPi / 2, pitch_ = 0;
      break;
  }
}

Vec3 Camera::eye() const {
  const Vec3 dir(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                 std::cos(pitch_) * std::cos(yaw_));
  return target_ + distance_ * dir;
}

Eigen::Matrix4f Camera::view() const {
  const Vec3 e = eye();
  const Vec3 f = (target_ - e).normalized();
  const Vec3 r = f.cross(Vec3::UnitY()).normalized();
  const Vec3 u = r.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float n = std::max(0.01f, distance_ - 2 * scene_radius_);
  const float f = distance_ + 2 * scene_radius_;
  const float t = 1.0f / std::tan(fov_y_ / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  if (ortho_) {
    const float half = distance_ / t;  // half the view's height at the target
    m(0, 0) = 1 / (half * aspect);
    m(1, 1) = 1 / half;
    m(2, 2) = -2 / (f - n);
    m(2, 3) = -(f + n) / (f - n);
    m(3, 3) = 1;
    return m;
  }
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

}  // namespace holo::view
