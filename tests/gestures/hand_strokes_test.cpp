// Gestures as a hand draws them (issue 22, item 3; issue 24, item 3): the strokes of
// tests/gestures/data/hand_strokes.txt come from scripts/make-hand-strokes.py, an independent
// model of hand motion (rounded corners, the two-thirds power law, wobble, hooks, device rate and
// noise) with near misses drawn the same way — not from stroke_generator.hpp. Every class must
// reach precision and recall ≥ 0.95 on each half, and every variant (way of drawing) be read right
// ≥ 90 % of the time, on each half: "tune" (which the recognizers were developed
// against) and "held-out" (which they were not).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "render/plugins/plugin_host.hpp"
#include "editing/sketch/sketch_operations.hpp"

namespace {

struct LabelledStroke {
  std::string truth, split, variant;
  lwv::Stroke stroke;
};

std::vector<LabelledStroke> readStrokes(const std::string& file) {
  std::ifstream in(file);
  std::vector<LabelledStroke> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    LabelledStroke s;
    std::size_t n = 0;
    fields >> s.truth >> s.split >> s.variant >> n;
    for (std::size_t i = 0; i < n; ++i) {
      double x = 0, y = 0;
      fields >> x >> y;
      s.stroke.points.push_back({x, y, 0.01 * static_cast<double>(i), 1});
    }
    if (fields) out.push_back(std::move(s));
  }
  return out;
}

const std::vector<std::string> kClasses{"pigtail", "drill-down", "roll-up", "arrow", "none"};

using Confusion = std::map<std::string, std::map<std::string, int>>;  // truth → recognised → count

double precisionOf(const Confusion& m, const std::string& c) {
  int predicted = 0;
  for (const auto& t : kClasses) predicted += m.count(t) && m.at(t).count(c) ? m.at(t).at(c) : 0;
  const int hit = m.count(c) && m.at(c).count(c) ? m.at(c).at(c) : 0;
  return predicted ? static_cast<double>(hit) / predicted : 1.0;
}

double recallOf(const Confusion& m, const std::string& c) {
  int actual = 0;
  if (m.count(c))
    for (const auto& [p, n] : m.at(c)) actual += n;
  const int hit = m.count(c) && m.at(c).count(c) ? m.at(c).at(c) : 0;
  return actual ? static_cast<double>(hit) / actual : 0.0;
}

std::string markdown(const Confusion& m) {
  std::ostringstream out;
  out << "| drawn \\ recognised |";
  for (const auto& c : kClasses) out << ' ' << c << " |";
  out << " precision | recall |\n|---|";
  for (std::size_t i = 0; i < kClasses.size() + 2; ++i) out << "---|";
  out << '\n' << std::fixed << std::setprecision(3);
  for (const auto& t : kClasses) {
    out << "| " << t << " |";
    for (const auto& c : kClasses) out << ' ' << (m.count(t) && m.at(t).count(c) ? m.at(t).at(c) : 0) << " |";
    out << ' ' << precisionOf(m, t) << " | " << recallOf(m, t) << " |\n";
  }
  return out.str();
}

}  // namespace

TEST(HandDrawnGestures, EveryClassHasPrecisionAndRecallOfAtLeast095OnBothHalves) {
  const auto strokes = readStrokes(LWV_HAND_STROKES);
  ASSERT_GT(strokes.size(), 1000u) << "the stroke file was not read: " << LWV_HAND_STROKES;
  lwv::kernel::PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  std::map<std::string, Confusion> bySplit;
  std::map<std::string, std::map<std::string, int>> missesByVariant;  // "split class/variant" → recognised → count
  std::map<std::string, std::pair<int, int>> byVariant;               // "split class/variant" → (right, drawn)
  for (const auto& s : strokes) {
    const auto r = lwv::kernel::recognizeSketch(host, s.stroke, "stroke");
    const std::string got = r.gesture.empty() ? "none" : r.gesture;
    ++bySplit[s.split][s.truth][got];
    auto& [right, drawn] = byVariant[s.split + " " + s.truth + "/" + s.variant];
    ++drawn, right += got == s.truth;
    if (got == s.truth) continue;
    ++missesByVariant[s.split + " " + s.truth + "/" + s.variant][got];
    if (std::getenv("LWV_GESTURE_REASONS") && s.split == std::string(std::getenv("LWV_GESTURE_REASONS")))
      for (const auto& name : host.names(lwv::PluginKind::Gesture)) {  // why each recognizer said no (or yes)
        const auto mine = host.create<lwv::PluginKind::Gesture>(name)->recognize(s.stroke);
        std::cout << s.truth << "/" << s.variant << " " << name << ": " << mine.confidence << " " << mine.reason << '\n';
      }
  }
  for (const auto& split : {"tune", "held-out"}) {
    const Confusion& m = bySplit[split];
    std::cout << "### " << split << "\n\n" << markdown(m) << '\n';
    for (const auto& c : kClasses) {
      EXPECT_GE(precisionOf(m, c), 0.95) << split << ": precision of " << c;
      EXPECT_GE(recallOf(m, c), 0.95) << split << ": recall of " << c;
    }
  }
  // No way of drawing carries the figures for another: every variant — each head of an arrow, each
  // near miss — is read right ≥ 90 % of the time on its own.
  for (const auto& [variant, counts] : byVariant)
    EXPECT_GE(counts.first, 0.9 * counts.second) << variant << ": " << counts.first << " of " << counts.second;
  for (const auto& [variant, got] : missesByVariant)
    for (const auto& [as, n] : got) std::cout << "missed: " << variant << " read as " << as << ": " << n << '\n';
}
