// Lit-sphere styles in sessions: {"color":[r,g,b], "texture":"file.png", "ambient":A, "diffuse":D,
// "specular":S, "shininess":N, "contour":{"color":[r,g,b],"width":W},
// "central_transparency":{"radius":R,"band":B}} — every field optional (the defaults of
// LitSphereStyle); widths, radius and band are fractions of the sphere's radius.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "render/styles/lit_sphere.hpp"

namespace lwv::kernel {

/// Throws InputError naming `what` (an unknown field, a value out of range, a texture that cannot be read).
LitSphereStyle parseLitSphereStyle(const nlohmann::json& j, const std::string& what);
nlohmann::json litSphereStyleJson(const LitSphereStyle& style);

}  // namespace lwv::kernel
