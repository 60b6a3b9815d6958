#include "render/styles/style_json.hpp"

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

using nlohmann::json;

std::array<float, 3> colour(const json& v, const std::string& what, const char* key) {
  if (!v.is_array() || v.size() != 3) throw InputError(what, std::string("'") + key + "' must be [r,g,b]");
  std::array<float, 3> c{};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!v[k].is_number() || !(v[k].get<double>() >= 0 && v[k].get<double>() <= 1))
      throw InputError(what, std::string("'") + key + "' components must lie in [0,1]");
    c[k] = v[k].get<float>();
  }
  return c;
}

double number(const json& j, const char* key, double fallback, const std::string& what) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw InputError(what, std::string("'") + key + "' must be a number");
  return j[key].get<double>();
}

}  // namespace

LitSphereStyle parseLitSphereStyle(const json& j, const std::string& what) {
  if (!j.is_object()) throw InputError(what, "a style must be an object");
  for (const auto& [key, value] : j.items())
    if (key != "color" && key != "texture" && key != "ambient" && key != "diffuse" && key != "specular" && key != "shininess" &&
        key != "contour" && key != "central_transparency")
      throw InputError(what, "unknown field '" + key + "' of a style");
  LitSphereStyle s;
  if (j.contains("color")) s.color = colour(j["color"], what, "color");
  if (j.contains("texture")) {
    if (!j["texture"].is_string()) throw InputError(what, "'texture' must be a PNG file name");
    s.texture = j["texture"].get<std::string>();
  }
  s.ambient = number(j, "ambient", s.ambient, what);
  s.diffuse = number(j, "diffuse", s.diffuse, what);
  s.specular = number(j, "specular", s.specular, what);
  s.shininess = number(j, "shininess", s.shininess, what);
  if (j.contains("contour")) {
    const auto& c = j["contour"];
    if (!c.is_object()) throw InputError(what, "'contour' must be {\"color\":[r,g,b],\"width\":W}");
    s.contour = true;
    if (c.contains("color")) s.contourColor = colour(c["color"], what, "contour color");
    s.contourWidth = number(c, "width", s.contourWidth, what);
  }
  if (j.contains("central_transparency")) {
    const auto& c = j["central_transparency"];
    if (!c.is_object()) throw InputError(what, "'central_transparency' must be {\"radius\":R,\"band\":B}");
    s.centralTransparency = true;
    s.transparencyRadius = number(c, "radius", s.transparencyRadius, what);
    s.transparencyBand = number(c, "band", s.transparencyBand, what);
  }
  checkStyle(s, what);
  if (!s.texture.empty()) generateSphereMap(s, defaultStyleLight(), 4);  // the texture must be readable now
  return s;
}

json litSphereStyleJson(const LitSphereStyle& s) {
  json j{{"color", s.color}, {"ambient", s.ambient}, {"diffuse", s.diffuse}, {"specular", s.specular}, {"shininess", s.shininess}};
  if (!s.texture.empty()) j["texture"] = s.texture;
  if (s.contour) j["contour"] = {{"color", s.contourColor}, {"width", s.contourWidth}};
  if (s.centralTransparency) j["central_transparency"] = {{"radius", s.transparencyRadius}, {"band", s.transparencyBand}};
  return j;
}

}  // namespace lwv::kernel
