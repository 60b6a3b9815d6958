#include <gtest/gtest.h>

#include <random>

#include <lwv/camera.hpp>

using lwv::operator*;  // the SDK's Vec3 operators (std::array arguments: no ADL into lwv)
using lwv::operator+;
using lwv::operator-;

TEST(Camera, ProjectToPixelInvertsPrimaryRay) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (bool ortho : {false, true})
    for (int k = 0; k < 200; ++k) {
      lwv::Camera c = lwv::framingCamera({40, 30, 20}, {1.0, 1.5, 2.0}, 360 * u(rng), 170 * u(rng) - 85, 0.5 + 2 * u(rng), ortho);
      if (k % 2) c.roll = 360 * u(rng) - 180;  // ABI 1.3: rolled views invert too
      const lwv::Viewport vp{320, 200};
      const double px = vp.width * u(rng), py = vp.height * u(rng);
      const lwv::Ray r = lwv::primaryRay(c, vp, px, py);
      const lwv::Vec3 p = r.origin + (c.distance * (0.5 + u(rng))) * r.direction;
      double qx = 0, qy = 0;
      ASSERT_TRUE(lwv::projectToPixel(c, vp, p, qx, qy));
      EXPECT_NEAR(qx, px, 1e-6);
      EXPECT_NEAR(qy, py, 1e-6);
    }
  const lwv::Camera c = lwv::framingCamera({10, 10, 10}, {1, 1, 1}, 0, 0, 1, false);
  const lwv::CameraBasis b = lwv::basisOf(c);
  double x, y;
  EXPECT_FALSE(lwv::projectToPixel(c, {10, 10}, b.eye - 1.0 * b.forward, x, y)) << "behind the camera";
}

TEST(Camera, RollTurnsTheImageAxesAboutTheViewDirectionAndZeroKeepsTheOldBasis) {
  const lwv::Camera plain = lwv::framingCamera({40, 30, 20}, {1, 1, 1}, 40, 25, 1, false);
  const lwv::CameraBasis b0 = lwv::basisOf(plain);
  for (double roll : {0.0, 30.0, 90.0, -120.0, 180.0}) {
    lwv::Camera c = plain;
    c.roll = roll;
    const lwv::CameraBasis b = lwv::basisOf(c);
    EXPECT_EQ(b.eye, b0.eye);
    EXPECT_EQ(b.forward, b0.forward);
    EXPECT_NEAR(lwv::dot(b.right, b.up), 0.0, 1e-12);
    EXPECT_NEAR(lwv::dot(b.up, b.forward), 0.0, 1e-12);
    const double r = roll * lwv::kDegToRad;
    EXPECT_NEAR(lwv::dot(b.up, b0.up), std::cos(r), 1e-12) << roll;
    EXPECT_NEAR(lwv::dot(b.up, b0.right), std::sin(r), 1e-12) << "positive roll turns up towards the unrolled right";
    EXPECT_NEAR(lwv::dot(lwv::cross(b.right, b.up), b.forward), -1.0, 1e-12) << "still right-handed as before";
    if (roll == 0.0) {
      EXPECT_TRUE(b.right == b0.right && b.up == b0.up);
    }
  }
}
