#include "session/session.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include <lwv/camera.hpp>

#include "core/common/input_error.hpp"
#include "core/common/overloaded.hpp"
#include "core/common/number_ranges.hpp"
#include "core/io/bounded_read.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "session/session_commands.hpp"

namespace lwv::kernel {

namespace {

using nlohmann::json;

std::vector<lwv::PixelPoint> parsePoints(const json& j, const std::string& where, const lwv::Viewport& view) {
  if (!j.is_array() || j.empty()) throw InputError(where, "'points' must be a non-empty array of [x,y]");
  std::vector<lwv::PixelPoint> points;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& p = j[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(where, "point " + std::to_string(i) + " is not [x,y]");
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0 || x >= view.width || y >= view.height)
      throw InputError(where, "point " + std::to_string(i) + " (" + p.dump() + ") is outside the " + std::to_string(view.width) +
                                  "x" + std::to_string(view.height) + " image");
    points.push_back({x, y});
  }
  return resampleStroke(points);  // at the image's resolution: what a stroke costs follows its length
}

lwv::ParameterValue parseParameter(const lwv::ParameterSpec& spec, const json& v, const std::string& where) {
  const std::string what = "parameter '" + spec.name + "'";
  switch (spec.type) {
    case lwv::ParameterType::Number: {
      if (!v.is_number()) throw InputError(where, what + " must be a number");
      const double x = v.get<double>();
      if (!std::isfinite(x) || x < spec.minValue || x > spec.maxValue)
        throw InputError(where, what + " must lie in [" + std::to_string(spec.minValue) + ", " + std::to_string(spec.maxValue) + "]");
      return x;
    }
    case lwv::ParameterType::Color: {
      if (!v.is_array() || v.size() != 3) throw InputError(where, what + " must be [r,g,b]");
      std::array<float, 3> c{};
      for (int k = 0; k < 3; ++k) {
        if (!v[k].is_number() || !(v[k].get<double>() >= 0.0 && v[k].get<double>() <= 1.0))
          throw InputError(where, what + " components must lie in [0,1]");
        c[k] = v[k].get<float>();
      }
      return c;
    }
    case lwv::ParameterType::Choice: {
      if (!v.is_string()) throw InputError(where, what + " must be a string");
      const auto s = v.get<std::string>();
      if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
        throw InputError(where, what + " must be one of its choices, not '" + s + "'");
      return s;
    }
    case lwv::ParameterType::Boolean:
      if (!v.is_boolean()) throw InputError(where, what + " must be true or false");
      return v.get<bool>();
    case lwv::ParameterType::Text:
      if (!v.is_string()) throw InputError(where, what + " must be a string");
      return v.get<std::string>();
  }
  throw InputError(where, what + " has an unknown type");
}

ToolOperation parseTool(const json& op, const std::string& where, const PluginHost& host, const lwv::Viewport& view) {
  if (!op["tool"].is_string()) throw InputError(where, "'tool' must be a string");
  ToolOperation o;
  o.tool = op["tool"].get<std::string>();
  if (!host.find(lwv::PluginKind::Tool, o.tool)) {
    std::string known;
    for (const auto& n : host.names(lwv::PluginKind::Tool)) known += (known.empty() ? "" : ", ") + n;
    throw InputError(where, "unknown tool '" + o.tool + "' (loaded: " + (known.empty() ? "none" : known) + ")");
  }
  if (!op.contains("points")) throw InputError(where, "a tool operation needs 'points'");
  if (op.contains("slice")) {
    // In the plane's voxel coordinates, checked against the grid when applied (no bundle here).
    const auto& s = op["slice"];
    const std::string axis = s.is_object() && s.contains("axis") && s["axis"].is_string() ? s["axis"].get<std::string>() : "";
    if (!s.is_object() || s.size() != 2 || (axis != "x" && axis != "y" && axis != "z") || !s.contains("index") ||
        !s["index"].is_number_unsigned() || s["index"].get<std::uint64_t>() >= (std::uint64_t{1} << 31))
      throw InputError(where, "'slice' must be {\"axis\":\"x\"|\"y\"|\"z\",\"index\":K} (K a whole number)");
    o.slice = SlicePlane{axis[0] - 'x', static_cast<std::int64_t>(s["index"].get<std::uint64_t>())};
    o.points = parsePoints(op["points"], where, {std::uint32_t{1} << 31, std::uint32_t{1} << 31});
  } else {
    o.points = parsePoints(op["points"], where, view);
  }
  if (op.contains("scope")) {
    const auto s = op["scope"].is_string() ? op["scope"].get<std::string>() : "";
    if (s == "local") o.scope = lwv::Scope::Local;
    else if (s == "group") o.scope = lwv::Scope::Group;
    else if (s == "global") o.scope = lwv::Scope::Global;
    else throw InputError(where, "'scope' must be local, group or global");
  }
  lwv::ToolInfo info;
  try {
    info = host.create<lwv::PluginKind::Tool>(o.tool)->info();
  } catch (const std::exception& e) {
    throw InputError(where, std::string("tool '") + o.tool + "' failed: " + e.what());
  }
  for (const auto& spec : info.parameters) o.parameters[spec.name] = lwv::defaultValue(spec);
  if (op.contains("inference")) {
    const auto m = op["inference"].is_string() ? op["inference"].get<std::string>() : "";
    if (m != "clusters" && m != "relative-visibility")
      throw InputError(where, "'inference' must be clusters or relative-visibility");
    o.relativeVisibility = m == "relative-visibility";
  }
  if (op.contains("brush")) {
    const auto& b = op["brush"];
    if (!b.is_number_integer() || b.get<long long>() < 1 || b.get<long long>() > 200)
      throw InputError(where, "'brush' must be a whole number of pixels in [1, 200]");
    o.brush = b.get<int>();
  }
  for (const auto& item : op.items()) {  // (not a structured binding: clang 14 cannot capture one below)
    const std::string& key = item.key();
    const json& value = item.value();
    if (key == "tool" || key == "points" || key == "scope" || key == "inference" || key == "brush" || key == "slice") continue;
    const auto spec = std::find_if(info.parameters.begin(), info.parameters.end(), [&](const auto& s) { return s.name == key; });
    if (spec == info.parameters.end()) throw InputError(where, "unknown parameter '" + key + "' for tool '" + o.tool + "'");
    o.parameters[key] = parseParameter(*spec, value, where);
  }
  return o;
}

SessionView parseView(const json& v, const std::string& where) {
  if (!v.is_object()) throw InputError(where, "'view' must be an object");
  SessionView view;
  for (const auto& [key, value] : v.items()) {
    if (key == "width" || key == "height") {
      if (!value.is_number_unsigned() || value.get<std::uint64_t>() < 1 || value.get<std::uint64_t>() > 16384)
        throw InputError(where, "view '" + key + "' must be a whole number of pixels in [1, 16384]");
      (key == "width" ? view.width : view.height) = static_cast<std::uint32_t>(value.get<std::uint64_t>());
    } else if (key == "ortho") {
      if (!value.is_boolean()) throw InputError(where, "view 'ortho' must be true or false");
      view.orthographic = value.get<bool>();
    } else if (key == "azimuth" || key == "elevation" || key == "roll" || key == "zoom" || key == "pan") {
      // The ranges of the CLI's view flags (common/number_ranges.hpp), so that a session replays
      // exactly the views the command line accepts.
      const std::string name = "view '" + key + "'";
      auto number = [&](const json& x, const NumberRange& range) {
        if (!x.is_number()) throw InputError(where, name + " must hold numbers");
        return checkedNumber(x.get<double>(), {name, range.lo, range.hi}, where);
      };
      if (key == "pan") {
        if (!value.is_array() || value.size() != 2) throw InputError(where, "view 'pan' must be [x,y]");
        view.panX = number(value[0], ranges::kPan), view.panY = number(value[1], ranges::kPan);
      } else {
        double& field = key == "azimuth" ? view.azimuth : key == "elevation" ? view.elevation : key == "roll" ? view.roll : view.zoom;
        field = number(value, key == "azimuth"     ? ranges::kAzimuth
                              : key == "elevation" ? ranges::kElevation
                              : key == "roll"      ? ranges::kRoll
                                                   : ranges::kZoom);
      }
    } else {
      throw InputError(where, "unknown field '" + key + "' of a view");
    }
  }
  return view;
}

ViewOperation parseViewEntry(const json& op, const std::string& where) {
  if (op.size() != 1) throw InputError(where, "a view entry holds only 'view'");
  return {parseView(op["view"], where)};
}

SplitOperation parseSplit(const json& op, const std::string& where, const lwv::Viewport& view) {
  if (op.size() != 1) throw InputError(where, "a split entry holds only 'split' (its stroke)");
  return {parsePoints(op["split"], where, view)};
}

AnnotateOperation parseAnnotation(const json& op, const std::string& where, const lwv::Viewport& view) {
  AnnotateOperation o;
  o.points = parsePoints(op["annotate"], where, view);
  if (!op.contains("text") || !op["text"].is_string() || op["text"].get<std::string>().empty())
    throw InputError(where, "an annotation needs a non-empty 'text'");
  o.text = op["text"].get<std::string>();
  for (const auto& [key, value] : op.items())
    if (key != "annotate" && key != "text") throw InputError(where, "unknown field '" + key + "' of an annotation");
  return o;
}

// A command's own fields are read by its entry in the command table.
SessionOperation parseCommand(const json& op, const std::string& where) {
  const auto name = op["command"].is_string() ? op["command"].get<std::string>() : "";
  const SessionCommand* command = findSessionCommand(name);
  if (!command) throw InputError(where, "unknown command '" + op["command"].dump() + "'");
  return command->parse(op, where);
}

SketchOperation parseSketch(const json& op, const std::string& where, const PluginHost& host, const lwv::Viewport& view) {
  SketchOperation o;
  o.points = parsePoints(op["sketch"], where, view);
  if (op.contains("color")) {
    const auto& c = op["color"];
    if (!c.is_array() || c.size() != 3) throw InputError(where, "'color' must be [r,g,b]");
    for (int k = 0; k < 3; ++k) {
      if (!c[k].is_number() || !ranges::kColour.contains(c[k].get<double>()))
        throw InputError(where, "'color' components must lie in [0,1]");
      o.color[k] = c[k].get<float>();
    }
  }
  for (const auto& [key, value] : op.items())
    if (key != "sketch" && key != "color" && key != "source" && key != "destination")
      throw InputError(where, "unknown field '" + key + "' of a sketch");
  o.gesture = recognizeSketch(host, strokeThrough(o.points), where).gesture;  // checked (and recognised) before anything applies
  if (op.contains("source") != op.contains("destination"))
    throw InputError(where, "a style transfer needs both 'source' and 'destination' strokes");
  if (op.contains("source")) {
    if (o.gesture != "arrow")
      throw InputError(where, "'source' and 'destination' follow an arrow, but the sketch was recognised as " +
                                  (o.gesture.empty() ? std::string("a colored line") : "'" + o.gesture + "'"));
    o.source = parsePoints(op["source"], where + " source", view);
    o.destination = parsePoints(op["destination"], where + " destination", view);
  }
  return o;
}

// One entry of "operations"; `view` is the image its strokes are in.
SessionOperation parseOperation(const json& op, const std::string& where, const PluginHost& host, const lwv::Viewport& view) {
  if (!op.is_object()) throw InputError(where, "not an object");
  const int kinds = op.contains("tool") + op.contains("sketch") + op.contains("command") + op.contains("annotate") +
                    op.contains("view") + op.contains("split");
  if (kinds != 1) throw InputError(where, "needs exactly one of 'tool', 'sketch', 'command', 'annotate', 'split' or 'view'");
  if (op.contains("view")) return parseViewEntry(op, where);
  if (op.contains("split")) return parseSplit(op, where, view);
  if (op.contains("annotate")) return parseAnnotation(op, where, view);
  if (op.contains("tool")) return parseTool(op, where, host, view);
  if (op.contains("command")) return parseCommand(op, where);
  return parseSketch(op, where, host, view);
}

}  // namespace

Session parseSession(const std::string& text, const std::string& what, const PluginHost& host, const lwv::Viewport& view) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(what, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("version") || j["version"] != 1)
    throw InputError(what, "expected {\"version\":1,\"operations\":[...]}");
  if (!j.contains("operations") || !j["operations"].is_array()) throw InputError(what, "'operations' must be an array");
  Session s;
  lwv::Viewport current = view;  // the image the strokes are in: the given one, then each "view" entry's
  for (std::size_t i = 0; i < j["operations"].size(); ++i) {
    SessionOperation op = parseOperation(j["operations"][i], what + ": operation " + std::to_string(i), host, current);
    if (const auto* v = std::get_if<ViewOperation>(&op)) current = v->view.viewport();
    s.operations.push_back(std::move(op));
  }
  return s;
}

Session readSession(const std::filesystem::path& file, const PluginHost& host, const lwv::Viewport& view) {
  return parseSession(readBoundedFile(file), file.string(), host, view);
}

namespace {

json pointsJson(const std::vector<lwv::PixelPoint>& points) {
  json a = json::array();
  for (const auto& p : points) a.push_back({p.x, p.y});
  return a;
}

json parameterJson(const lwv::ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* c = std::get_if<std::array<float, 3>>(&v)) return {(*c)[0], (*c)[1], (*c)[2]};
  return std::get<std::string>(v);
}

json viewJson(const SessionView& view) {
  json j = {{"width", view.width}, {"height", view.height}, {"azimuth", view.azimuth}, {"elevation", view.elevation},
            {"zoom", view.zoom},   {"pan", {view.panX, view.panY}}, {"ortho", view.orthographic}};
  if (view.roll != 0) j["roll"] = view.roll;  // only the presets roll: other views stay as they were written
  return j;
}

json toolJson(const ToolOperation& op) {
  json j;
  j["tool"] = op.tool;
  j["points"] = pointsJson(op.points);
  if (op.scope) j["scope"] = *op.scope == lwv::Scope::Local ? "local" : *op.scope == lwv::Scope::Group ? "group" : "global";
  if (op.relativeVisibility) j["inference"] = "relative-visibility";
  if (op.brush != kDefaultBrush) j["brush"] = op.brush;
  if (op.slice) j["slice"] = {{"axis", std::string(1, static_cast<char>('x' + op.slice->axis))}, {"index", op.slice->index}};
  for (const auto& [name, value] : op.parameters) j[name] = parameterJson(value);
  return j;
}

json sketchJson(const SketchOperation& op) {
  json j;
  j["sketch"] = pointsJson(op.points);
  j["color"] = {op.color[0], op.color[1], op.color[2]};
  if (op.transfersStyle()) j["source"] = pointsJson(op.source), j["destination"] = pointsJson(op.destination);
  return j;
}

// A command's fields are written by its entry in the command table.
template <SessionCommandType Command>
json commandJson(const SessionOperation& op) {
  json j;
  j["command"] = Command::kCommand;
  commandOf(op)->write(op, j);
  return j;
}

json operationJson(const SessionOperation& op) {
  return std::visit(Overloaded{
                        [](const ToolOperation& tool) { return toolJson(tool); },
                        [](const SketchOperation& sketch) { return sketchJson(sketch); },
                        [](const AnnotateOperation& a) { return json{{"annotate", pointsJson(a.points)}, {"text", a.text}}; },
                        [](const SplitOperation& split) { return json{{"split", pointsJson(split.points)}}; },
                        [](const ViewOperation& view) { return json{{"view", viewJson(view.view)}}; },
                        [&]<SessionCommandType Command>(const Command&) { return commandJson<Command>(op); },
                    },
                    op);
}

}  // namespace

std::string writeSession(const Session& session) {
  std::string out = "{\"version\":1,\"operations\":[\n";
  for (std::size_t i = 0; i < session.operations.size(); ++i)
    out += "  " + operationJson(session.operations[i]).dump() + (i + 1 < session.operations.size() ? ",\n" : "\n");
  return out + "]}\n";
}

ToolStrokeOptions strokeOptionsOf(const ToolOperation& op) {
  return {op.tool, op.parameters, op.scope, op.brush, op.relativeVisibility, op.slice};
}

}  // namespace lwv::kernel
