#include "render/view_presets.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <lwv/camera.hpp>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// A patient-space (LPS) direction in the grid's world space (world = index × spacing): the
/// transpose of the direction matrix, which is orthonormal.
lwv::Vec3 toWorld(const Orientation& o, const lwv::Vec3& patient) {
  lwv::Vec3 w{};
  for (int a = 0; a < 3; ++a) w[a] = lwv::dot(o.axis(a), patient);
  return lwv::normalized(w);
}

struct Look {
  lwv::Vec3 forward, up;  ///< in patient space (LPS)
};

Look lookOf(ViewPreset preset) {
  constexpr lwv::Vec3 L{1, 0, 0}, R{-1, 0, 0}, P{0, 1, 0}, A{0, -1, 0}, S{0, 0, 1}, I{0, 0, -1};
  switch (preset) {
    case ViewPreset::Anterior: return {P, S};   // from the front, looking towards the back
    case ViewPreset::Posterior: return {A, S};
    case ViewPreset::Left: return {R, S};       // from the patient's left side
    case ViewPreset::Right: return {L, S};
    case ViewPreset::Superior: return {I, A};   // from above, the face at the top
    case ViewPreset::Inferior: return {S, A};
  }
  return {P, S};
}

}  // namespace

std::optional<ViewPreset> parseViewPreset(std::string_view name) {
  for (const auto p : {ViewPreset::Anterior, ViewPreset::Posterior, ViewPreset::Left, ViewPreset::Right,
                       ViewPreset::Superior, ViewPreset::Inferior})
    if (name == toString(p)) return p;
  return std::nullopt;
}

const char* toString(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Anterior: return "anterior";
    case ViewPreset::Posterior: return "posterior";
    case ViewPreset::Left: return "left";
    case ViewPreset::Right: return "right";
    case ViewPreset::Superior: return "superior";
    case ViewPreset::Inferior: return "inferior";
  }
  return "anterior";
}

PresetAngles presetAngles(const Orientation& orientation, ViewPreset preset, const std::string& what) {
  if (!orientation.patient)
    throw InputError(what, std::string("--view ") + toString(preset) +
                               ": the volume has no patient orientation (its file gave none, as raw and VTI files and "
                               "NRRD files without a patient space do not; the default view shows the grid's axes)");
  const Look look = lookOf(preset);
  return cameraAngles(toWorld(orientation, look.forward), toWorld(orientation, look.up));
}

PresetAngles cameraAngles(const lwv::Vec3& f, const lwv::Vec3& u) {
  // lwv::basisOf: the eye sits at −forward = (sin az cos el, sin el, cos az cos el); at the
  // poles (|forward_y| = 1) any azimuth does, and roll turns up into place.
  PresetAngles a;
  a.elevation = std::asin(std::clamp(-f[1], -1.0, 1.0)) * kRadToDeg;
  a.azimuth = (std::abs(f[0]) + std::abs(f[2]) > 1e-12) ? std::atan2(-f[0], -f[2]) * kRadToDeg : 0.0;
  lwv::Camera c;
  c.azimuth = a.azimuth;
  c.elevation = a.elevation;
  const lwv::CameraBasis unrolled = lwv::basisOf(c);
  a.roll = std::atan2(lwv::dot(u, unrolled.right), lwv::dot(u, unrolled.up)) * kRadToDeg;
  if (std::abs(a.roll) < 1e-9) a.roll = 0.0;
  return a;
}

}  // namespace lwv::kernel
