// Gesture recognition measured: ≥ 200 generated strokes per gesture and per non-gesture shape
// (pigtail, V, Λ, arrow; line, arc, wave),
// with random scale (0.4–3), rotation (any for pigtails and non-gestures, ±25° for the upright
// chevrons), jitter (0–1.5 px) and speed (0.3–4 points per pixel); precision and recall per class
// and the confusion matrix. Usage: lwv_gesture_bench [--per-class N]
#include <iostream>
#include <map>
#include <random>

#include <nlohmann/json.hpp>

#include "../gestures/stroke_generator.hpp"
#include "render/plugins/plugin_host.hpp"
#include "editing/sketch/sketch_operations.hpp"

int main(int argc, char** argv) {
  int perClass = 250;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--per-class") perClass = std::stoi(argv[i + 1]);
  lwv::kernel::PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  const std::vector<std::pair<std::string, std::string>> shapes{{"pigtail", "pigtail"}, {"v", "drill-down"},
                                                                {"caret", "roll-up"},   {"arrow", "arrow"},
                                                                {"line", "none"},
                                                                {"arc", "none"},        {"wave", "none"}};
  const std::vector<std::string> classes{"pigtail", "drill-down", "roll-up", "arrow", "none"};
  std::map<std::string, std::map<std::string, int>> confusion;  // truth → recognised → count
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pi = 3.14159265358979323846;
  for (const auto& [shape, truth] : shapes)
    for (int i = 0; i < perClass; ++i) {
      lwv::test::StrokeStyle s;
      s.scale = 0.4 + 2.6 * unit(rng);
      s.rotation = (truth == "drill-down" || truth == "roll-up") ? (unit(rng) - 0.5) * 50 * pi / 180 : unit(rng) * 2 * pi;
      s.jitter = 1.5 * unit(rng);
      s.density = 0.3 + 3.7 * unit(rng);
      s.seed = static_cast<unsigned>(rng());
      const auto r = lwv::kernel::recognizeSketch(host, lwv::test::makeStroke(shape, s), "stroke");
      ++confusion[truth][r.gesture.empty() ? "none" : r.gesture];
    }
  nlohmann::json out{{"per_shape", perClass}, {"classes", classes}};
  for (const auto& c : classes) {
    int tp = confusion[c][c], predicted = 0, actual = 0;
    for (const auto& t : classes) predicted += confusion[t][c], actual += confusion[c][t];
    out["precision"][c] = predicted ? static_cast<double>(tp) / predicted : 1.0;
    out["recall"][c] = actual ? static_cast<double>(tp) / actual : 1.0;
    for (const auto& p : classes) out["confusion"][c][p] = confusion[c][p];
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
