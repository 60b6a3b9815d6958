// lwv-studio --bench-latency: the editor's latencies as a user meets them, measured through the
// window's own paths (the view's keys, its mouse events, its render worker) on the open document:
// a scripted camera orbit (arrow keys: each a discrete change, answered by a coarse first frame
// and then the full one) and a paint stroke (mouse moves 10 ms apart). Prints one JSON document
// {"first_ms","refined_ms","stroke_update_ms","gui_max_block_ms"}: medians, except the longest
// time the GUI thread's event loop was blocked over the whole run.
#pragma once

#include <string>

namespace lwv::studio {

class MainWindow;

struct LatencyFigures {
  double firstMs = 0, refinedMs = 0, strokeUpdateMs = 0, guiMaxBlockMs = 0;
  std::string json() const;
};

/// Runs the script on `window` (a document open, the window shown); spins the event loop.
LatencyFigures measureLatency(MainWindow& window);

}  // namespace lwv::studio
