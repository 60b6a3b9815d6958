#include "commands/render_options.hpp"

#include "commands/number_options.hpp"
#include "render/view_presets.hpp"

namespace lwv::cli {

void ViewOptions::addTo(CLI::App& c) {
  c.add_option("--width", width, "Image width in pixels")->check(CLI::Range(1u, 16384u));
  c.add_option("--height", height, "Image height in pixels")->check(CLI::Range(1u, 16384u));
  c.add_option("--azimuth", azimuth, "Degrees about +y (0 looks along −z)")->check(within(kernel::ranges::kAzimuth));
  c.add_option("--elevation", elevation, "Degrees about the camera's right axis")->check(within(kernel::ranges::kElevation));
  c.add_option("--zoom", zoom, "1 frames the whole volume")->check(within(kernel::ranges::kZoom));
  c.add_flag("--ortho", ortho, "Orthographic projection (default perspective)");
}

void ViewOptions::addPresetTo(CLI::App& c) {
  c.add_option("--view", preset,
               "Show the patient from this side, upright (from the volume's patient orientation; replaces "
               "--azimuth/--elevation)")
      ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}))
      ->excludes("--azimuth")
      ->excludes("--elevation");
}

lwv::Camera ViewOptions::camera(const kernel::Volume& v, const std::string& source) const {
  if (preset.empty()) return lwv::framingCamera(v.dims, v.spacing, azimuth, elevation, zoom, ortho);
  const auto angles = kernel::presetAngles(v.orientation, *kernel::parseViewPreset(preset), source);
  lwv::Camera c = lwv::framingCamera(v.dims, v.spacing, angles.azimuth, angles.elevation, zoom, ortho);
  c.roll = angles.roll;
  return c;
}

void RenderOptions::addTo(CLI::App& c) {
  c.add_option("--renderer", renderer, "Renderer plugin name (cpu, cuda, ...)");
  c.add_option("--step", step, "Sampling step in voxels")->check(within(kernel::ranges::kStep));
  c.add_flag("--no-shade", noShade, "No gradient shading");
  c.add_option("--tf", tf, "Transfer function for every branch: {\"points\":[[v,r,g,b,a],...]}");
  c.add_option("--quality", quality, "reference: the renderer's most accurate mode")
      ->check(CLI::IsMember({"interactive", "reference"}));
  c.add_option("--background", background, "R,G,B,A in [0,1] (default transparent)")->delimiter(',')->expected(4)->check(within(kernel::ranges::kColour));
  c.add_option("--label-mode", labelMode, "nearest or classified (interpolated across branches)")
      ->check(CLI::IsMember({"nearest", "classified"}));
  c.add_option("--ert", earlyTermination, "Early ray termination at this opacity (1 disables)")->check(within(kernel::ranges::kEarlyTermination));
  c.add_flag("--no-skip", noSkip, "No empty-space skipping");
  c.add_option("--image-scale", imageScale, "Render at this fraction of the size, then upscale")
      ->check(within(kernel::ranges::kImageScale));
  c.add_option("--gradient", gradient, "on-the-fly or precomputed")->check(CLI::IsMember({"on-the-fly", "precomputed"}));
  c.add_option("--threads", threads, "Worker threads (0: one per core; more than the cores are clamped to them)");
}

lwv::RenderSettings RenderOptions::settings() const {
  lwv::RenderSettings s;
  s.step = step;
  s.shading = !noShade;
  s.referenceQuality = quality == "reference";
  s.labelMode = labelMode == "classified" ? lwv::LabelMode::Classified : lwv::LabelMode::Nearest;
  s.earlyTermination = earlyTermination >= 1.0 ? 2.0 : earlyTermination;
  s.emptySpaceSkipping = !noSkip;
  s.imageScale = imageScale;
  s.gradientMode = gradient == "precomputed" ? lwv::GradientMode::Precomputed : lwv::GradientMode::OnTheFly;
  s.threads = threads;
  if (background.size() == 4)
    for (int i = 0; i < 4; ++i) s.background[i] = static_cast<float>(background[i]);  // checked in [0,1] by within()
  return s;
}

kernel::TransferFunctionSpec RenderOptions::transferFunction(const kernel::Volume& volume) const {
  return tf.empty() ? kernel::defaultTransferFunction(volume.view()) : kernel::readTransferFunction(tf);
}

}  // namespace lwv::cli
