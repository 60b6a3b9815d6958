// A patient orientation in words: which patient direction each index axis points to most.
#pragma once

#include <string>

#include "core/volume/volume.hpp"

namespace lwv::kernel {

/// e.g. "LPS" for an axial DICOM series (x towards the patient's left, y posterior, z superior),
/// "RAS" for a NIfTI in its usual order; "" without a patient orientation.
std::string orientationCode(const Orientation& orientation);

}  // namespace lwv::kernel
