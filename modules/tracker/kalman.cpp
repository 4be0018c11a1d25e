#include "tracker/kalman.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace hibre::tracker {

void ConstantVelocityKalman::reset(const Eigen::Vector2d& position, double position_sigma,
                                   double velocity_sigma) {
  x_ << position, 0, 0;
  P_.setZero();
  P_.diagonal() << position_sigma * position_sigma, position_sigma * position_sigma,
      velocity_sigma * velocity_sigma, velocity_sigma * velocity_sigma;
}

void ConstantVelocityKalman::predict(double dt, double q) {
  if (!(std::isfinite(dt) && dt > 0)) {
    throw std::invalid_argument("ConstantVelocityKalman::predict: dt = " + std::to_string(dt) +
                                " must be finite and > 0");
  }
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  const double q11 = q * dt * dt * dt / 3, q12 = q * dt * dt / 2, q22 = q * dt;
  Q(0, 0) = Q(1, 1) = q11;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q12;
  Q(2, 2) = Q(3, 3) = q22;
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

double ConstantVelocityKalman::update(const Eigen::Vector2d& z, double sigma) {
  // H = [I 0]: the innovation covariance is the position block plus R.
  const Eigen::Vector2d y = z - x_.head<2>();
  const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * sigma * sigma;
  const Eigen::Matrix2d S_inv = S.inverse();
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S_inv;
  x_ += K * y;
  // Joseph form keeps P symmetric positive definite over long runs.
  Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  P_ = IKH * P_ * IKH.transpose() + K * (sigma * sigma) * K.transpose();
  return y.dot(S_inv * y);
}

}  // namespace hibre::tracker
