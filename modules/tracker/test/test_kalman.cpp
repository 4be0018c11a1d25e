// The constant-velocity Kalman filter against OpenCV's cv::KalmanFilter with
// the same model, and on a target moving at constant velocity.
#include <random>

#include <gtest/gtest.h>
#include <opencv2/video/tracking.hpp>

#include "tracker/kalman.hpp"

namespace hibre::tracker {
namespace {

TEST(Kalman, MatchesOpenCvKalmanFilter) {
  const double q = 5e4, sigma = 0.4, p0 = 0.4, v0 = 250;
  ConstantVelocityKalman ours;
  ours.reset({100, 200}, p0, v0);
  cv::KalmanFilter cv_kf(4, 2, 0, CV_64F);
  cv_kf.statePost = (cv::Mat_<double>(4, 1) << 100, 200, 0, 0);
  cv_kf.errorCovPost = cv::Mat::diag((cv::Mat_<double>(4, 1) << p0 * p0, p0 * p0, v0 * v0, v0 * v0));
  cv_kf.measurementMatrix = (cv::Mat_<double>(2, 4) << 1, 0, 0, 0, 0, 1, 0, 0);
  cv_kf.measurementNoiseCov = cv::Mat::eye(2, 2, CV_64F) * sigma * sigma;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.01, 0.1);
  std::normal_distribution<double> N(0, 2);
  for (int i = 0; i < 50; ++i) {
    const double dt = U(rng);
    cv_kf.transitionMatrix = (cv::Mat_<double>(4, 4) << 1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1);
    const double a = q * dt * dt * dt / 3, b = q * dt * dt / 2, c = q * dt;
    cv_kf.processNoiseCov = (cv::Mat_<double>(4, 4) << a, 0, b, 0, 0, a, 0, b, b, 0, c, 0, 0, b, 0, c);
    ours.predict(dt, q);
    cv_kf.predict();
    const Eigen::Vector2d z(100 + 30 * i * 0.05 + N(rng), 200 - 10 * i * 0.05 + N(rng));
    ours.update(z, sigma);
    cv_kf.correct((cv::Mat_<double>(2, 1) << z.x(), z.y()));
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(ours.state()(r), cv_kf.statePost.at<double>(r), 1e-8 * (1 + std::abs(ours.state()(r))));
      for (int s = 0; s < 4; ++s) {
        const double ref = cv_kf.errorCovPost.at<double>(r, s);
        EXPECT_NEAR(ours.covariance()(r, s), ref, 1e-8 * (1 + std::abs(ref)));
      }
    }
  }
}

TEST(Kalman, LearnsAConstantVelocityAndPredictsIt) {
  ConstantVelocityKalman kf;
  kf.reset({0, 0}, 0.3, 300);
  const Eigen::Vector2d v(120, -45);  // px/s
  const double dt = 0.04;
  for (int i = 1; i <= 100; ++i) {
    kf.predict(dt, 1e4);
    kf.update(v * (i * dt), 0.3);
  }
  EXPECT_LT((kf.velocity() - v).norm(), 1.0);
  kf.predict(dt, 1e4);
  EXPECT_LT((kf.position() - v * (101 * dt)).norm(), 0.1);
  // The predicted covariance grows with the prediction horizon: the window does.
  const double before = kf.position_covariance().trace();
  kf.predict(0.5, 1e4);
  EXPECT_GT(kf.position_covariance().trace(), 10 * before);
}

TEST(Kalman, RejectsANonPositiveTimeStep) {
  ConstantVelocityKalman kf;
  kf.reset({0, 0}, 1, 1);
  EXPECT_THROW(kf.predict(0, 1), std::invalid_argument);
  EXPECT_THROW(kf.predict(NAN, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::tracker
