#include <gtest/gtest.h>

#include <random>

#include <lwv/camera.hpp>

#include "render/session_view.hpp"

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

// A session view's pan is in radii of the sphere the camera frames (issue 22's surviving mutant:
// the single voxel's radius). A 3-voxel row has radius 1 and a single voxel is framed as a unit
// sphere (framingCamera), so a pan of (0.5, −0.25) moves the target by 0.5 along the image's
// right and −0.25 along its up in both.
TEST(SessionViewPan, MovesTheTargetByRadiiOfTheFramedSphereEvenForASingleVoxel) {
  for (const lwv::Dims dims : {lwv::Dims{3, 1, 1}, lwv::Dims{1, 1, 1}}) {
    lwv::kernel::SessionView view;
    view.azimuth = 30, view.elevation = 20;
    const lwv::Camera still = lwv::kernel::sessionCamera(view, dims, {1, 1, 1});
    view.panX = 0.5, view.panY = -0.25;
    const lwv::Camera panned = lwv::kernel::sessionCamera(view, dims, {1, 1, 1});
    const lwv::CameraBasis b = lwv::basisOf(still);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(panned.target[a], still.target[a] + 0.5 * b.right[a] - 0.25 * b.up[a], 1e-12)
          << dims[0] << " voxels, axis " << a;
  }
}
