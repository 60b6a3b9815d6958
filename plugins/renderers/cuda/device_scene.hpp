// The CUDA renderer's device side, behind a host-only interface: the .cu file owns every CUDA
// type, so the rest of the plugin compiles as plain C++.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <lwv/camera.hpp>
#include <lwv/image.hpp>
#include <lwv/renderer.hpp>

#include "occupancy_grid.hpp"
#include "transfer_table.hpp"
#include "volume_sampler.hpp"

namespace lwv::cuda {

/// Empty if a usable device exists, else why not (no device, driver too old, architecture).
std::string deviceUnavailableReason();

/// What a frame needs besides the scene: camera, image size and knobs.
struct FrameSettings {
  lwv::Camera camera;
  lwv::Viewport viewport;
  lwv::RenderSettings settings;
};

class DeviceScene {
 public:
  DeviceScene();
  ~DeviceScene();
  DeviceScene(const DeviceScene&) = delete;
  DeviceScene& operator=(const DeviceScene&) = delete;

  /// Uploads volume (as a float 3-D array, hardware trilinear) and labels. Throws PluginError,
  /// e.g. when the device lacks the memory.
  void uploadVolume(const rendering::SampledVolume& volume);
  /// The labels again, same grid (a split): the volume's texture stays.
  void uploadLabels(const rendering::SampledVolume& volume);
  /// Uploads precomputed gradients (float4 3-D array), or frees them when empty.
  void uploadGradients(const std::vector<float>& gradients);
  /// Uploads the listed rows of the styled table and its corrected opacities (all when empty or
  /// when the shape changed), and the occupancy grid.
  void uploadTables(const rendering::TableCopy& table, const std::vector<lwv::BranchId>& rows, bool reshape);
  void uploadOccupancy(const rendering::OccupancyGrid& grid);
  /// Uploads the table's 2-D widgets, their per-row masks and the rows' style factors.
  void uploadWidgets(const rendering::TableCopy& table);
  /// Uploads the table's sphere maps (all of one size) and per-row styles.
  void uploadLitSpheres(const rendering::TableCopy& table);

  /// Renders a frame; `milliseconds` measured with CUDA events around the kernel.
  lwv::Image render(const FrameSettings& frame, std::uint64_t& samples, double& milliseconds);
  std::vector<lwv::RayTrace> trace(const FrameSettings& frame, const std::vector<lwv::PixelPoint>& pixels);

  /// Table rows uploaded since the last call (reset by reading).
  std::uint64_t takeRowsUploaded();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lwv::cuda
