// Style transfer functions with coherent illumination ("Preserving coherent illumination in style
// transfer functions", after Bruckner & Gröller): a branch's style is a lit sphere map — the
// picture of a sphere in that material — and a sample takes its colour from the map at its
// eye-space normal. Maps are generated from a style and ONE light shared by all styles, so that
// changing the light re-lights every style the same way.
//
// Eye space: +x right, +y up, +z toward the viewer. A map is size × size, pixel (i, j) at
// u = 2(i + ½)/size − 1 (right), v = 1 − 2(j + ½)/size (up); inside the unit disc the normal is
// (u, v, √(1 − u² − v²)); outside, the map is transparent.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <lwv/camera.hpp>
#include <lwv/image.hpp>

namespace lwv::kernel {

struct LitSphereStyle {
  std::array<float, 3> color{0.9f, 0.85f, 0.75f};  ///< base colour, linear RGB [0,1]
  std::string texture;                             ///< PNG whose colours replace `color` (planar over the disc), or empty
  double ambient = 0.25, diffuse = 0.75, specular = 0.3, shininess = 32;
  /// Contour highlighting: a band of `contourWidth` (fraction of the radius) at the rim in
  /// `contourColor`, independent of the lighting.
  bool contour = false;
  std::array<float, 3> contourColor{0.1f, 0.1f, 0.1f};
  double contourWidth = 0.15;
  /// Central transparency: opacity = smoothstep(radius − band, radius + band, r), r the distance
  /// from the centre (fractions of the sphere's radius).
  bool centralTransparency = false;
  double transparencyRadius = 0.5, transparencyBand = 0.2;
  bool operator==(const LitSphereStyle&) const = default;
};

/// The default shared light: from the upper left, in front (eye space, normalized).
inline lwv::Vec3 defaultStyleLight() { return lwv::normalized({-0.4, 0.5, 0.77}); }

/// Checks a style and a light; throws InputError naming `what`.
void checkStyle(const LitSphereStyle& style, const std::string& what);
lwv::Vec3 checkedLight(const lwv::Vec3& light, const std::string& what);

/// The sphere map (premultiplied linear RGBA) of a style under `light` (eye space, any length > 0).
/// Throws InputError if the texture cannot be read.
lwv::Image generateSphereMap(const LitSphereStyle& style, const lwv::Vec3& light, std::uint32_t size = 128);

/// Generated maps by style, regenerated only when a style or the light changes.
class SphereMapCache {
 public:
  /// The maps for `styles` under `light`, in order; unchanged styles reuse their maps.
  const std::vector<lwv::Image>& maps(const std::vector<LitSphereStyle>& styles, const lwv::Vec3& light, std::uint32_t size = 128);
  std::size_t generated() const { return generated_; }  ///< maps made so far (tests)

 private:
  std::vector<std::pair<LitSphereStyle, lwv::Image>> made_;
  lwv::Vec3 light_{0, 0, 0};
  std::uint32_t size_ = 0;
  std::vector<lwv::Image> current_;
  std::size_t generated_ = 0;
};

}  // namespace lwv::kernel
