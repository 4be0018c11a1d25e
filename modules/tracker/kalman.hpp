#pragma once
// Constant-velocity Kalman filter on an image point: state (u, v, du/dt,
// dv/dt), white-acceleration process noise, position measurements. It drives
// the tracker's search window: centre = predicted position, size grows with
// the predicted position covariance (the paper's "future work", Section VII).
#include <Eigen/Core>

namespace hibre::tracker {

class ConstantVelocityKalman {
 public:
  // Starts at `position` with zero velocity.
  void reset(const Eigen::Vector2d& position, double position_sigma, double velocity_sigma);

  // Advances by dt seconds (dt > 0) with process noise Q = q [dt^3/3, dt^2/2;
  // dt^2/2, dt] per axis, q = acceleration_psd (px^2/s^3).
  void predict(double dt, double acceleration_psd);

  // Fuses a measured position; returns the innovation's squared Mahalanobis
  // distance (before the update), a consistency figure.
  double update(const Eigen::Vector2d& measured, double measurement_sigma);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  Eigen::Matrix2d position_covariance() const { return P_.topLeftCorner<2, 2>(); }
  const Eigen::Vector4d& state() const { return x_; }
  const Eigen::Matrix4d& covariance() const { return P_; }

 private:
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
};

}  // namespace hibre::tracker
