#include "bench/latency_bench.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "ui/main_window.hpp"
#include "ui/render_view.hpp"
#include "ui/tool_palette.hpp"

namespace lwv::studio {

namespace {

constexpr int kOrbitSteps = 9;
constexpr int kStrokeMoves = 30;
constexpr int kMoveIntervalMs = 10;
constexpr int kWatchIntervalMs = 2;  // the block watcher's period

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Runs the event loop until `done` or `limitMs` passed. It sleeps between events, as a user's
// does: processEvents with a time limit ignores WaitForMoreEvents and spun, taking one of this
// machine's two cores from the workers it measured. The block watch's timer (2 ms) wakes it, so
// `done` is looked at every 2 ms at least; a timer of its own wakes it at the limit.
void spinUntil(const std::function<bool()>& done, int limitMs) {
  QElapsedTimer clock;
  clock.start();
  QTimer limit;  // (wakes the loop at the limit, whatever else comes)
  limit.setSingleShot(true);
  limit.start(limitMs);
  while (!done() && clock.elapsed() < limitMs) QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
}

// The longest gap between two ticks of a fast timer, less its period: how long the event loop
// was kept from running.
class BlockWatch {
 public:
  BlockWatch() {
    timer_.setInterval(kWatchIntervalMs);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const double now = clock_.nsecsElapsed() / 1e6;
      if (last_ >= 0) worst_ = std::max(worst_, now - last_ - kWatchIntervalMs);
      last_ = now;
    });
    clock_.start();
    timer_.start();
  }
  double worstMs() const { return std::max(0.0, worst_); }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  double last_ = -1, worst_ = 0;
};

struct OrbitFigures {
  std::vector<double> first, refined;
};

OrbitFigures orbit(RenderView& view) {
  OrbitFigures out;
  for (int step = 0; step < kOrbitSteps; ++step) {
    QElapsedTimer clock;
    double first = -1, refined = -1;
    auto connection = QObject::connect(&view, &RenderView::frameRendered, [&](double, quint64, double scale) {
      const double ms = clock.nsecsElapsed() / 1e6;
      if (first < 0) first = ms;
      if (scale >= 1.0) refined = ms;
    });
    clock.start();
    QKeyEvent key(QEvent::KeyPress, Qt::Key_Left, Qt::NoModifier);
    QApplication::sendEvent(&view, &key);
    spinUntil([&] { return refined >= 0; }, 60000);
    QObject::disconnect(connection);
    if (first >= 0) out.first.push_back(first);
    if (refined >= 0) out.refined.push_back(refined);
  }
  return out;
}

void sendMouse(RenderView& view, QEvent::Type type, QPointF at, Qt::MouseButtons buttons, std::uint64_t timestamp) {
  QMouseEvent e(type, at, view.mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  e.setTimestamp(timestamp);
  QApplication::sendEvent(&view, &e);
}

// Per move: from the moment it was handed over to the first frame shown after the batch that
// applied it.
std::vector<double> stroke(MainWindow& window) {
  RenderView& view = *window.renderView();
  StudioDocument& document = window.document();
  window.setMode(EditMode::Paint);
  window.palette()->selectTool("colorize");
  QElapsedTimer clock;
  clock.start();
  std::vector<double> handedAt;           // per point: when it was handed over
  std::size_t applied = 0, credited = 0;  // points applied by the worker, points whose latency is known
  bool frameOwed = false;
  std::vector<double> latencies;
  auto progressed = QObject::connect(&document, &StudioDocument::strokeProgressed, [&](int pointsApplied) {
    applied = static_cast<std::size_t>(pointsApplied);
    frameOwed = true;
  });
  auto shown = QObject::connect(&view, &RenderView::frameRendered, [&](double, quint64, double) {
    if (!frameOwed) return;
    frameOwed = false;
    const double now = clock.nsecsElapsed() / 1e6;
    for (; credited < applied && credited < handedAt.size(); ++credited) latencies.push_back(now - handedAt[credited]);
  });
  const QPointF centre(view.width() / 2.0, view.height() / 2.0);
  auto at = [&](int i) { return centre + QPointF(-45 + 3 * i, 0.5 * (i % 3)); };
  handedAt.push_back(clock.nsecsElapsed() / 1e6);
  sendMouse(view, QEvent::MouseButtonPress, at(0), Qt::LeftButton, 0);
  for (int i = 1; i <= kStrokeMoves; ++i) {
    spinUntil([&] { return clock.elapsed() >= i * kMoveIntervalMs; }, 1000);
    handedAt.push_back(clock.nsecsElapsed() / 1e6);
    sendMouse(view, QEvent::MouseMove, at(i), Qt::LeftButton, static_cast<std::uint64_t>(i * kMoveIntervalMs));
  }
  sendMouse(view, QEvent::MouseButtonRelease, at(kStrokeMoves), Qt::NoButton, (kStrokeMoves + 1) * kMoveIntervalMs);
  spinUntil([&] { return credited >= handedAt.size() - 1; }, 120000);
  QObject::disconnect(progressed);
  QObject::disconnect(shown);
  document.settle();
  return latencies;
}

}  // namespace

std::string LatencyFigures::json() const {
  char text[256];
  std::snprintf(text, sizeof text, "{\"first_ms\":%.1f,\"refined_ms\":%.1f,\"stroke_update_ms\":%.1f,\"gui_max_block_ms\":%.1f}",
                firstMs, refinedMs, strokeUpdateMs, guiMaxBlockMs);
  return text;
}

LatencyFigures measureLatency(MainWindow& window) {
  RenderView& view = *window.renderView();
  view.refine();  // the scene built, a full frame's time known (the coarse scale follows from it)
  BlockWatch watch;
  const OrbitFigures orbitFigures = orbit(view);
  const std::vector<double> strokeFigures = stroke(window);
  LatencyFigures out;
  out.firstMs = median(orbitFigures.first);
  out.refinedMs = median(orbitFigures.refined);
  out.strokeUpdateMs = median(strokeFigures);
  out.guiMaxBlockMs = watch.worstMs();
  return out;
}

}  // namespace lwv::studio
