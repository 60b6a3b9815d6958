// The orientation marker in a corner of the 3-D view (what Slicer and ParaView users read a view
// by): an arrow per index axis of the volume as the camera sees it, labelled with the patient
// direction the axis points to most (L or R, P or A, S or I: the file's orientation, as the view
// presets use it) or x, y, z where the file gave none. Pure geometry, no widgets: the view draws
// it and the tests check it.
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include <lwv/camera.hpp>

#include "core/volume/patient_axes.hpp"
#include "core/volume/volume.hpp"

namespace lwv::studio {

struct MarkerArrow {
  int axis = 0;        ///< the volume's index axis: 0 x, 1 y, 2 z
  double x = 0, y = 0;  ///< the arrow's tip on the screen for a unit axis: x to the right, y down
  double depth = 0;    ///< > 0 towards the viewer, < 0 away (drawn first, so nearer arrows cover it)
  char label = 'x';
};

/// The three arrows, farthest first. The renderer draws the box in index × spacing, so the
/// screen direction of index axis a is the world axis a; only the label reads the orientation.
inline std::array<MarkerArrow, 3> orientationMarker(const lwv::Camera& camera, const kernel::Orientation& orientation) {
  const lwv::CameraBasis basis = lwv::basisOf(camera);
  const std::string code = kernel::orientationCode(orientation);  // "" without a patient orientation
  std::array<MarkerArrow, 3> arrows;
  for (int a = 0; a < 3; ++a) {
    lwv::Vec3 axis{0, 0, 0};
    axis[static_cast<std::size_t>(a)] = 1.0;
    MarkerArrow& arrow = arrows[static_cast<std::size_t>(a)];
    arrow.axis = a;
    arrow.x = lwv::dot(axis, basis.right);
    arrow.y = -lwv::dot(axis, basis.up);
    arrow.depth = -lwv::dot(axis, basis.forward);
    arrow.label = code.size() == 3 ? code[static_cast<std::size_t>(a)] : static_cast<char>('x' + a);
  }
  std::sort(arrows.begin(), arrows.end(), [](const MarkerArrow& p, const MarkerArrow& q) { return p.depth < q.depth; });
  return arrows;
}

}  // namespace lwv::studio
