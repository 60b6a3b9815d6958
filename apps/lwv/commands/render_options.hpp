// View and render flags (CLI.md), shared by render, apply and bench.
#pragma once

#include <algorithm>
#include <string>

#include <CLI/CLI.hpp>

#include <lwv/camera.hpp>
#include <lwv/renderer.hpp>

#include "render/transfer_function_spec.hpp"
#include "core/volume/volume.hpp"

namespace lwv::cli {

struct ViewOptions {
  std::uint32_t width = 800, height = 600;
  double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
  bool ortho = false;
  std::string preset;  ///< --view (render, apply): anterior, posterior, left, right, superior, inferior

  void addTo(CLI::App& command);
  /// --view, for the commands that render a bundle (render, apply): the preset's azimuth,
  /// elevation and roll replace --azimuth/--elevation (a session's own view entries may roll too).
  void addPresetTo(CLI::App& command);
  /// `source` names the bundle in the error of a preset for a volume without a patient orientation.
  lwv::Camera camera(const kernel::Volume& volume, const std::string& source = "") const;
  lwv::Viewport viewport() const { return {width, height}; }
};

struct RenderOptions {
  std::string renderer = "cpu";
  double step = 0.5;
  bool noShade = false;
  std::string tf;
  std::string quality = "interactive";
  std::vector<double> background;
  std::string labelMode = "nearest";
  double earlyTermination = 0.99;
  bool noSkip = false;
  double imageScale = 1.0;
  std::string gradient = "on-the-fly";
  unsigned threads = 0;

  void addTo(CLI::App& command);
  lwv::RenderSettings settings() const;
  /// --tf, or the automatic default for the volume.
  kernel::TransferFunctionSpec transferFunction(const kernel::Volume& volume) const;
};

}  // namespace lwv::cli
