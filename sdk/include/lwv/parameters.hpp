// lwv SDK — parameters a tool or gesture declares, so a front end can build its controls
// (colour picker, slider, choice) without knowing the plugin.
#pragma once

#include <array>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace lwv {

enum class ParameterType { Number, Color, Choice, Boolean, Text };

/// One declared parameter. Number: [minValue, maxValue] with defaultNumber. Color: linear RGB in
/// [0,1]. Choice: one of `choices`, default `defaultText`. Text: free text, default `defaultText`.
struct ParameterSpec {
  std::string name;         ///< key in sessions and ParameterValues, e.g. "color", "strength"
  std::string label;        ///< for people, e.g. "Colour"
  std::string description;
  ParameterType type = ParameterType::Number;
  double minValue = 0.0;
  double maxValue = 1.0;
  double defaultNumber = 0.0;
  std::array<float, 3> defaultColor{1.f, 1.f, 1.f};
  bool defaultBoolean = false;
  std::vector<std::string> choices;
  std::string defaultText;
};

using ParameterValue = std::variant<double, std::array<float, 3>, std::string, bool>;

/// The declared default of a parameter, as the value of its type.
inline ParameterValue defaultValue(const ParameterSpec& s) {
  switch (s.type) {
    case ParameterType::Number: return s.defaultNumber;
    case ParameterType::Color: return s.defaultColor;
    case ParameterType::Boolean: return s.defaultBoolean;
    default: return s.defaultText;
  }
}

/// Values by parameter name. The kernel fills every declared parameter (defaults where the user
/// gave none) and checks types and ranges before a plugin sees them.
using ParameterValues = std::map<std::string, ParameterValue>;

}  // namespace lwv
