// The CUDA renderer's device side, behind a host-only interface: the .cu files own every CUDA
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

/// Where the device takes a scene's voxels from: the renderer's float copy of the normalized
/// scalars (the float layout, 4 B per voxel on the device), or the scene's own 8- or 16-bit codes
/// and the normalized value of every code (the compact layout: 1 or 2 B per voxel; issue 28).
struct VoxelSource {
  const float* values = nullptr;            ///< the float layout; null: the compact layout
  lwv::VolumeView codes;                    ///< the compact layout: uint8, uint16 or int16 voxels
  const std::vector<float>* table = nullptr;  ///< the compact layout: rendering::normalizedTableOf(codes)
  const lwv::BranchId* labels = nullptr;    ///< one per voxel, or null: every voxel is branch 0
};

class DeviceScene {
 public:
  DeviceScene();
  ~DeviceScene();
  DeviceScene(const DeviceScene&) = delete;
  DeviceScene& operator=(const DeviceScene&) = delete;

  /// Uploads the voxels (a 3-D array, hardware trilinear), the labels and `outline`'s second
  /// property, freeing the previous scene's first. Throws PluginError, e.g. when the device
  /// lacks the memory. `outline` gives the grid and spacing.
  void uploadVolume(const rendering::SampledVolume& outline, const VoxelSource& voxels);
  /// The labels again, same grid (a split): the volume's texture stays.
  void uploadLabels(const lwv::BranchId* labels, std::size_t count);
  /// Frees the volume, its gradients, labels and property.
  void releaseVolume();
  /// The device memory free now, in bytes.
  std::uint64_t freeMemory() const;
  /// The device bytes held for the voxels: scalars, labels, property, gradients.
  std::uint64_t voxelBytes() const;
  /// Uploads precomputed gradients (float4 3-D array); frees them, returning false, when empty or
  /// when the device lacks the memory (shading then takes them on the fly).
  bool uploadGradients(const std::vector<float>& gradients);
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
