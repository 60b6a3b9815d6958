#include "render/transfer_function_2d_spec.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/input_error.hpp"
#include "core/io/bounded_read.hpp"

namespace lwv::kernel {

namespace {

using nlohmann::json;

std::array<float, 2> interval(const json& w, const char* key, const std::string& what, bool required = true) {
  if (!w.contains(key)) {
    if (required) throw InputError(what, std::string("needs '") + key + "': [low, high]");
    return {0.f, 1.f};
  }
  const json& v = w[key];
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw InputError(what, std::string("'") + key + "' must be [low, high]");
  const double lo = v[0].get<double>(), hi = v[1].get<double>();
  if (!(lo >= 0 && hi <= 1 && lo <= hi)) throw InputError(what, std::string("'") + key + "' must satisfy 0 ≤ low ≤ high ≤ 1");
  return {static_cast<float>(lo), static_cast<float>(hi)};
}

lwv::TransferWidget2D widgetOf(const json& w, const std::string& what) {
  if (!w.is_object()) throw InputError(what, "not an object");
  for (const auto& [key, value] : w.items())
    if (key != "shape" && key != "intensity" && key != "property" && key != "top" && key != "color" && key != "opacity" &&
        key != "branches")
      throw InputError(what, "unknown field '" + key + "'");
  lwv::TransferWidget2D out;
  const std::string shape = w.contains("shape") && w["shape"].is_string() ? w["shape"].get<std::string>() : "rectangle";
  if (shape == "trapezoid") out.shape = lwv::TransferWidget2D::Shape::Trapezoid;
  else if (shape != "rectangle") throw InputError(what, "'shape' must be rectangle or trapezoid");
  const auto x = interval(w, "intensity", what), y = interval(w, "property", what);
  out.x0 = x[0], out.x1 = x[1], out.y0 = y[0], out.y1 = y[1];
  const auto top = interval(w, "top", what, out.shape == lwv::TransferWidget2D::Shape::Trapezoid);
  out.topX0 = out.shape == lwv::TransferWidget2D::Shape::Trapezoid ? top[0] : out.x0;
  out.topX1 = out.shape == lwv::TransferWidget2D::Shape::Trapezoid ? top[1] : out.x1;
  if (!w.contains("color") || !w["color"].is_array() || w["color"].size() != 3) throw InputError(what, "needs 'color': [r,g,b]");
  for (int k = 0; k < 3; ++k) {
    const auto& c = w["color"][k];
    if (!c.is_number() || !(c.get<double>() >= 0 && c.get<double>() <= 1)) throw InputError(what, "'color' components must lie in [0,1]");
    out.color[static_cast<std::size_t>(k)] = c.get<float>();
  }
  if (!w.contains("opacity") || !w["opacity"].is_number() || !(w["opacity"].get<double>() >= 0 && w["opacity"].get<double>() <= 1))
    throw InputError(what, "needs 'opacity' in [0,1]");
  out.opacity = w["opacity"].get<float>();
  if (w.contains("branches")) {
    if (!w["branches"].is_array()) throw InputError(what, "'branches' must be an array of branch ids");
    for (const auto& b : w["branches"]) {
      if (!b.is_number_unsigned() || b.get<std::uint64_t>() > 65535) throw InputError(what, "'branches' holds something that is not a branch id");
      out.branches.push_back(static_cast<lwv::BranchId>(b.get<std::uint64_t>()));
    }
    if (out.branches.empty()) throw InputError(what, "'branches' is empty (leave it out for every branch)");
  }
  return out;
}

}  // namespace

TransferFunction2DSpec parseTransferFunction2D(const std::string& text, const std::string& what) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(what, std::string("not valid JSON (") + e.what() + ")");
  }
  return transferFunction2DFrom(j, what);
}

TransferFunction2DSpec transferFunction2DFrom(const json& j, const std::string& what) {
  if (!j.is_object() || !j.contains("widgets") || !j["widgets"].is_array())
    throw InputError(what, "expected {\"property\":\"susan\"|\"gradient\",\"widgets\":[...]}");
  TransferFunction2DSpec spec;
  if (j.contains("property")) {
    spec.property = j["property"].is_string() ? j["property"].get<std::string>() : "";
    if (spec.property != "susan" && spec.property != "gradient") throw InputError(what, "'property' must be susan or gradient");
  }
  if (j.contains("susan")) {
    const auto& s = j["susan"];
    if (!s.is_object()) throw InputError(what, "'susan' must be {\"radius\",\"threshold\",\"k\"}");
    for (const char* key : {"radius", "threshold", "k"})
      if (s.contains(key) && !s[key].is_number()) throw InputError(what, std::string("'susan' '") + key + "' must be a number");
    spec.susan.radius = s.value("radius", spec.susan.radius);
    spec.susan.threshold = s.value("threshold", spec.susan.threshold);
    spec.susan.k = s.value("k", spec.susan.k);
  }
  if (j["widgets"].size() > lwv::kMaxWidgets2D) throw InputError(what, "more than 32 widgets");
  for (std::size_t i = 0; i < j["widgets"].size(); ++i)
    spec.function.widgets.push_back(widgetOf(j["widgets"][i], what + ": widget " + std::to_string(i)));
  return spec;
}

bool sameWidget(const lwv::TransferWidget2D& a, const lwv::TransferWidget2D& b) {
  return a.shape == b.shape && a.x0 == b.x0 && a.x1 == b.x1 && a.topX0 == b.topX0 && a.topX1 == b.topX1 && a.y0 == b.y0 &&
         a.y1 == b.y1 && a.color == b.color && a.opacity == b.opacity && a.branches == b.branches;
}

bool TransferFunction2DSpec::operator==(const TransferFunction2DSpec& other) const {
  const auto& w = function.widgets;
  const auto& v = other.function.widgets;
  return property == other.property && susan == other.susan && w.size() == v.size() &&
         std::equal(w.begin(), w.end(), v.begin(), sameWidget);
}

std::string propertyKey(const std::string& property, const SusanParams& susan) {
  if (property != "susan") return property;
  return "susan " + json(susan.radius).dump() + " " + json(susan.threshold).dump() + " " + json(susan.k).dump();
}

json transferFunction2DJson(const TransferFunction2DSpec& spec) {
  json widgets = json::array();
  for (const auto& w : spec.function.widgets) {
    const bool trapezoid = w.shape == lwv::TransferWidget2D::Shape::Trapezoid;
    json o{{"shape", trapezoid ? "trapezoid" : "rectangle"},
           {"intensity", {w.x0, w.x1}},
           {"property", {w.y0, w.y1}},
           {"color", w.color},
           {"opacity", w.opacity}};
    if (trapezoid) o["top"] = {w.topX0, w.topX1};
    if (!w.branches.empty()) o["branches"] = w.branches;
    widgets.push_back(std::move(o));
  }
  return {{"property", spec.property},
          {"susan", {{"radius", spec.susan.radius}, {"threshold", spec.susan.threshold}, {"k", spec.susan.k}}},
          {"widgets", std::move(widgets)}};
}

TransferFunction2DSpec readTransferFunction2D(const std::filesystem::path& file) {
  return parseTransferFunction2D(readBoundedFile(file), file.string());
}

}  // namespace lwv::kernel
