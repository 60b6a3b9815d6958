// A small scatter-plot rasteriser for benchmark reports: log–log axes with labelled decades,
// points, and a polyline (e.g. the Pareto front), into an lwv::Image for writePng. Text uses a
// built-in 5×7 bitmap font, so reports need no plotting tool.
#pragma once

#include <string>
#include <vector>

#include <lwv/image.hpp>

namespace lwv::kernel {

struct PlotSeries {
  std::vector<std::pair<double, double>> points;  ///< (x, y), both > 0 (log axes)
  std::array<float, 3> color{0.2f, 0.4f, 0.8f};
  bool line = false;  ///< join the points in order instead of drawing markers
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  std::uint32_t width = 800, height = 560;
};

lwv::Image plotLogLog(const PlotSpec& spec);

}  // namespace lwv::kernel
