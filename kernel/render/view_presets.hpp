// View presets from a volume's patient orientation (--view anterior|posterior|left|right|
// superior|inferior): the camera angles that show the patient from that side, upright —
// superior up for the four side views, anterior up seen from above or below — whatever the
// file's index order. The voxels stay in that order; only the camera turns.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <lwv/camera.hpp>

#include "core/volume/patient_axes.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel {

enum class ViewPreset { Anterior, Posterior, Left, Right, Superior, Inferior };

/// "anterior" → Anterior, …; nullopt for anything else.
std::optional<ViewPreset> parseViewPreset(std::string_view name);
const char* toString(ViewPreset preset);

struct PresetAngles {
  double azimuth = 0, elevation = 0, roll = 0;  ///< degrees, as lwv::Camera takes them
};

/// The angles of `preset` for a volume of `orientation`. Throws InputError naming `what` when the
/// volume has no patient orientation (raw, VTI, NRRD without a patient space: nothing says
/// where anterior is).
PresetAngles presetAngles(const Orientation& orientation, ViewPreset preset, const std::string& what);

/// The angles of the camera that looks along `forward` with `up` at the top of the image (world
/// space, unit length, orthogonal): elevation in [−90, 90], azimuth 0 at the poles.
PresetAngles cameraAngles(const lwv::Vec3& forward, const lwv::Vec3& up);

}  // namespace lwv::kernel
