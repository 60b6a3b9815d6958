// The orientation marker's geometry (issue 27 item 4): known cameras, known arrows.
#include <gtest/gtest.h>

#include "model/orientation_marker.hpp"

using lwv::studio::MarkerArrow;
using lwv::studio::orientationMarker;

namespace {

const MarkerArrow& arrowOf(const std::array<MarkerArrow, 3>& arrows, int axis) {
  for (const auto& a : arrows)
    if (a.axis == axis) return a;
  throw std::logic_error("no arrow");
}

lwv::Camera cameraAt(double azimuth, double elevation, double roll = 0) {
  lwv::Camera c = lwv::framingCamera({10, 10, 10}, {1, 1, 1}, azimuth, elevation, 1, true);
  c.roll = roll;
  return c;
}

}  // namespace

// Azimuth 0, elevation 0 looks down −z: x points right, y up the screen, z at the viewer.
TEST(OrientationMarker, TheDefaultViewShowsXRightYUpAndZTowardsTheViewer) {
  const auto arrows = orientationMarker(cameraAt(0, 0), {});
  EXPECT_NEAR(arrowOf(arrows, 0).x, 1.0, 1e-12);
  EXPECT_NEAR(arrowOf(arrows, 0).y, 0.0, 1e-12);
  EXPECT_NEAR(arrowOf(arrows, 1).y, -1.0, 1e-12);  // screen y grows downwards
  EXPECT_NEAR(arrowOf(arrows, 2).depth, 1.0, 1e-12);
  EXPECT_EQ(arrows.back().axis, 2);  // the nearest is drawn last
  EXPECT_EQ(arrowOf(arrows, 0).label, 'x');
  EXPECT_EQ(arrowOf(arrows, 2).label, 'z');
}

TEST(OrientationMarker, ARolledCameraTurnsTheArrowsWithTheImage) {
  const auto arrows = orientationMarker(cameraAt(0, 0, 90), {});
  // Rolled a quarter turn, x points along the screen's vertical and y along its horizontal.
  EXPECT_NEAR(std::abs(arrowOf(arrows, 0).y), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(arrowOf(arrows, 1).x), 1.0, 1e-12);
}

TEST(OrientationMarker, ArrowsAreLabelledWithThePatientDirections) {
  lwv::kernel::Orientation lps;  // an axial DICOM series: x to the left, y posterior, z superior
  lps.patient = true;
  const auto arrows = orientationMarker(cameraAt(30, 20), lps);
  EXPECT_EQ(arrowOf(arrows, 0).label, 'L');
  EXPECT_EQ(arrowOf(arrows, 1).label, 'P');
  EXPECT_EQ(arrowOf(arrows, 2).label, 'S');
  lwv::kernel::Orientation flipped = lps;  // x running to the patient's right
  flipped.direction[0] = -1.0;
  EXPECT_EQ(arrowOf(orientationMarker(cameraAt(30, 20), flipped), 0).label, 'R');
}
