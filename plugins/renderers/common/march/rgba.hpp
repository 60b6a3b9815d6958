// A classified sample's colour: straight RGB, opacity, and what the opacity correction and the
// lit-sphere styles need to know of it. Host and device.
#pragma once

#include "host_device.hpp"

namespace lwv::rendering {

template <typename Real>
struct Rgba4 {
  Real r = 0, g = 0, b = 0, a = 0;
  Real corrected = -1;  ///< opacity already corrected for the regular step, or −1 if not known
  Real brightness = 1;  ///< the row's brightness (lit-sphere styles take it on their map's colour)
};

}  // namespace lwv::rendering
