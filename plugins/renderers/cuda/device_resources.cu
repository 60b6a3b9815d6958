// The CUDA renderer's device resources: what DeviceScene keeps on the GPU and how it gets there.
// Scalars go into a 3-D array read through textures — of normalized floats (the float layout) or
// of the volume's own 8/16-bit codes (the compact layout, issue 28) — the styled table and its
// corrected opacities into 2-D arrays (linear along the value axis, rows at their centres),
// labels, the property, widgets, styles and the occupancy grid into global memory. The kernels
// that read them are render_kernels.cu.
#include <cuda_runtime.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <lwv/error.hpp>

#include "device_params.hpp"
#include "device_scene.hpp"

namespace lwv::cuda {

namespace {

void check(cudaError_t status, const char* what) {
  if (status != cudaSuccess)
    throw lwv::PluginError(std::string("cuda renderer: ") + what + ": " + cudaGetErrorString(status));
}

template <typename T>
struct DeviceBuffer {
  T* ptr = nullptr;
  std::size_t count = 0;
  void resize(std::size_t n, const char* what) {
    if (n == count) return;
    release();
    if (n) check(cudaMalloc(&ptr, n * sizeof(T)), what);
    count = n;
  }
  /// At least n elements, the contents not kept: for buffers reused call after call (a frame, a
  /// stroke's traces), which a size that changes (coarse and full frames, 215 or 256 seeds) would
  /// otherwise free and allocate again each time.
  void reserve(std::size_t n, const char* what) {
    if (n > count) resize(n, what);
  }
  void release() {
    if (ptr) cudaFree(ptr);
    ptr = nullptr;
    count = 0;
  }
  ~DeviceBuffer() { release(); }
};

// Page-locked host memory for the frames' way back: a copy from the device into it runs at the
// bus's speed, where a copy into pageable memory goes through the driver's own staging in pieces
// (an 8 MB frame took milliseconds more). Kept between frames; grown, never shrunk.
struct PinnedBuffer {
  float* ptr = nullptr;
  std::size_t count = 0;
  void reserve(std::size_t n, const char* what) {
    if (n <= count) return;
    release();
    check(cudaMallocHost(&ptr, n * sizeof(float)), what);
    count = n;
  }
  void release() {
    if (ptr) cudaFreeHost(ptr);
    ptr = nullptr;
    count = 0;
  }
  ~PinnedBuffer() { release(); }
};

struct TextureArray {
  cudaArray_t array = nullptr;
  cudaTextureObject_t texture = 0;
  cudaTextureObject_t pointTexture = 0;  // the same array without filtering
  void release() {
    if (texture) cudaDestroyTextureObject(texture);
    if (pointTexture) cudaDestroyTextureObject(pointTexture);
    pointTexture = 0;
    if (array) cudaFreeArray(array);
    texture = 0;
    array = nullptr;
  }
  ~TextureArray() { release(); }
};

cudaTextureObject_t makeTexture(cudaArray_t array, bool linear, cudaTextureReadMode readMode = cudaReadModeElementType) {
  cudaResourceDesc res{};
  res.resType = cudaResourceTypeArray;
  res.res.array.array = array;
  cudaTextureDesc tex{};
  tex.addressMode[0] = tex.addressMode[1] = tex.addressMode[2] = cudaAddressModeClamp;
  tex.filterMode = linear ? cudaFilterModeLinear : cudaFilterModePoint;
  tex.readMode = readMode;
  tex.normalizedCoords = 0;
  cudaTextureObject_t object = 0;
  check(cudaCreateTextureObject(&object, &res, &tex, nullptr), "creating a texture");
  return object;
}

template <typename T>
void upload3d(TextureArray& t, const T* data, const lwv::Dims& dims, const char* what) {
  t.release();
  const cudaChannelFormatDesc format = cudaCreateChannelDesc<T>();
  const cudaExtent extent = make_cudaExtent(dims[0], dims[1], dims[2]);
  check(cudaMalloc3DArray(&t.array, &format, extent), what);
  cudaMemcpy3DParms copy{};
  copy.srcPtr = make_cudaPitchedPtr(const_cast<T*>(data), dims[0] * sizeof(T), dims[0], dims[1]);
  copy.dstArray = t.array;
  copy.extent = extent;
  copy.kind = cudaMemcpyHostToDevice;
  check(cudaMemcpy3D(&copy), what);
  t.texture = makeTexture(t.array, true);
  t.pointTexture = makeTexture(t.array, false);
}

// How the compact layout stores a volume's codes: 8-bit ones as they are; 16-bit ones (int16 read
// by its 16 bits) as round((value − min) · spread), spread = 65535 / (max − min) ≥ 1, so that
// distinct values stay distinct and the texture unit's 16-bit filtering is 1/65535 of the range.
// A 16-bit voxel's value from its bits (int16 read as signed).
double valueOfBits(std::uint16_t bits, bool isSigned) {
  return isSigned ? static_cast<double>(static_cast<std::int16_t>(bits)) : static_cast<double>(bits);
}

struct CodeSpread {
  bool bytes = true;
  double lowest = 0, spread = 1;
  std::uint16_t stored(std::uint16_t bits, bool isSigned) const {
    const double value = valueOfBits(bits, isSigned);
    return static_cast<std::uint16_t>(std::lround(std::clamp((value - lowest) * spread, 0.0, 65535.0)));
  }
};

CodeSpread spreadOf(const lwv::VolumeView& v) {
  CodeSpread c;
  c.bytes = v.type == lwv::ScalarType::UInt8;
  if (c.bytes) return c;
  c.lowest = v.minValue;
  c.spread = v.maxValue > v.minValue ? 65535.0 / (v.maxValue - v.minValue) : 1.0;
  return c;
}

// The compact layout's array: the codes as CodeSpread stores them (16-bit ones through a staging
// slab). Its filtered texture reads [0,1]; its point texture the stored codes.
void uploadCodes(TextureArray& t, const lwv::VolumeView& v, const CodeSpread& codes, const char* what) {
  t.release();
  const cudaChannelFormatDesc format = codes.bytes ? cudaCreateChannelDesc<unsigned char>() : cudaCreateChannelDesc<unsigned short>();
  const cudaExtent extent = make_cudaExtent(v.dims[0], v.dims[1], v.dims[2]);
  check(cudaMalloc3DArray(&t.array, &format, extent), what);
  const std::size_t elementBytes = codes.bytes ? 1 : 2, slice = std::size_t{v.dims[0]} * v.dims[1];
  const std::size_t slabSlices = std::max<std::size_t>(1, (std::size_t{32} << 20) / std::max<std::size_t>(slice, 1));
  const bool isSigned = v.type == lwv::ScalarType::Int16;
  std::vector<std::uint16_t> staging;
  for (std::size_t z0 = 0; z0 < v.dims[2]; z0 += slabSlices) {
    const std::size_t slices = std::min<std::size_t>(slabSlices, v.dims[2] - z0);
    const void* source = static_cast<const unsigned char*>(v.data) + z0 * slice * elementBytes;
    if (!codes.bytes) {
      const auto* bits = static_cast<const std::uint16_t*>(source);
      staging.resize(slices * slice);
      for (std::size_t i = 0; i < staging.size(); ++i) staging[i] = codes.stored(bits[i], isSigned);
      source = staging.data();
    }
    cudaMemcpy3DParms copy{};
    copy.srcPtr = make_cudaPitchedPtr(const_cast<void*>(source), v.dims[0] * elementBytes, v.dims[0], v.dims[1]);
    copy.dstArray = t.array;
    copy.dstPos = make_cudaPos(0, 0, z0);
    copy.extent = make_cudaExtent(v.dims[0], v.dims[1], slices);
    copy.kind = cudaMemcpyHostToDevice;
    check(cudaMemcpy3D(&copy), what);
  }
  t.texture = makeTexture(t.array, true, cudaReadModeNormalizedFloat);
  t.pointTexture = makeTexture(t.array, false);
}

// The device's table, indexed by stored code: the host table's value of each code the volume can
// hold (16-bit: every value in [min, max]; other entries are never read).
std::vector<float> storedCodeTable(const lwv::VolumeView& v, const CodeSpread& codes, const std::vector<float>& table) {
  if (codes.bytes) return table;
  std::vector<float> stored(65536, 0.f);
  const bool isSigned = v.type == lwv::ScalarType::Int16;
  for (std::uint32_t bits = 0; bits < 65536; ++bits) {
    const double value = valueOfBits(static_cast<std::uint16_t>(bits), isSigned);
    if (value >= v.minValue && value <= v.maxValue) stored[codes.stored(static_cast<std::uint16_t>(bits), isSigned)] = table[bits];
  }
  return stored;
}

}  // namespace

std::string deviceUnavailableReason() {
  int count = 0;
  const cudaError_t status = cudaGetDeviceCount(&count);
  if (status == cudaErrorNoDevice || (status == cudaSuccess && count == 0)) return "no CUDA device";
  if (status == cudaErrorInsufficientDriver) {
    if (void* driver = dlopen("libcuda.so.1", RTLD_LAZY | RTLD_LOCAL)) {
      dlclose(driver);
    } else {
      return "no NVIDIA driver (libcuda.so.1 not found)";
    }
  }
  if (status == cudaErrorInsufficientDriver)
    return "the NVIDIA driver is missing or too old for CUDA " + std::to_string(CUDART_VERSION / 1000) + "." +
           std::to_string(CUDART_VERSION % 1000 / 10);
  if (status != cudaSuccess) return std::string("CUDA is not usable: ") + cudaGetErrorString(status);
  cudaDeviceProp prop{};
  if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return "cannot query the CUDA device";
  if (prop.major < 9)
    return std::string("the CUDA device ") + prop.name + " has compute capability " + std::to_string(prop.major) + "." +
           std::to_string(prop.minor) + "; this build targets 9.0 (Hopper) and later";
  return {};
}

struct DeviceScene::Impl {
  DeviceParams params;
  TextureArray volume, gradients, table, corrected;
  DeviceBuffer<unsigned short> labels;
  DeviceBuffer<unsigned char> occupancy;
  DeviceBuffer<float> silhouette, property, widgets, brightness, keep;
  DeviceBuffer<unsigned> widgetMask;
  DeviceBuffer<float> sphereMaps;
  DeviceBuffer<int> litSphere;
  DeviceBuffer<float> valueTable;  // the compact layout's normalized value per code
  std::size_t scalarBytes = 0;     // per voxel, as the volume's array holds it
  DeviceBuffer<float4> image;
  PinnedBuffer imageOnHost;
  // A trace's pixels, samples (capacity per ray) and sample counts, and the samples' way back.
  DeviceBuffer<double> tracePixels;
  DeviceBuffer<float> traceSamples;
  DeviceBuffer<int> traceLengths;
  PinnedBuffer traceOnHost;
  DeviceBuffer<unsigned long long> counter;
  std::vector<float> hostCorrected;
  std::uint64_t rowsUploaded = 0;
  cudaEvent_t start = nullptr, stop = nullptr;

  void setFrame(const FrameSettings& f, const lwv::Viewport& vp) {
    const lwv::CameraBasis b = lwv::basisOf(f.camera);
    for (int a = 0; a < 3; ++a) {
      params.eye[a] = b.eye[a];
      params.forward[a] = b.forward[a];
      params.right[a] = b.right[a];
      params.up[a] = b.up[a];
    }
    const double aspect = static_cast<double>(vp.width) / vp.height;
    params.halfY = f.camera.orthographic ? f.camera.orthoHalfHeight : std::tan(0.5 * f.camera.fovY * lwv::kDegToRad);
    params.halfX = params.halfY * aspect;
    params.ortho = f.camera.orthographic;
    params.width = static_cast<int>(vp.width);
    params.height = static_cast<int>(vp.height);
    const lwv::RenderSettings& s = f.settings;
    const double voxel = std::min({params.spacing[0], params.spacing[1], params.spacing[2]});
    params.delta = static_cast<float>(s.step * voxel);
    params.invVoxel = static_cast<float>(1.0 / voxel);
    params.earlyTermination = s.referenceQuality ? 2.f : static_cast<float>(s.earlyTermination);
    params.skipping = s.emptySpaceSkipping && !s.referenceQuality;
    params.shading = s.shading;
    params.classified = s.labelMode == lwv::LabelMode::Classified;
    params.precomputed = s.gradientMode == lwv::GradientMode::Precomputed && params.gradients != 0;
    for (int c = 0; c < 4; ++c) params.background[c] = s.background[c];
  }
};

DeviceScene::DeviceScene() : impl_(std::make_unique<Impl>()) {
  check(cudaEventCreate(&impl_->start), "creating an event");
  check(cudaEventCreate(&impl_->stop), "creating an event");
  impl_->counter.resize(1, "allocating a counter");
}

DeviceScene::~DeviceScene() {
  if (impl_->start) cudaEventDestroy(impl_->start);
  if (impl_->stop) cudaEventDestroy(impl_->stop);
}

void DeviceScene::uploadLabels(const lwv::BranchId* labels, std::size_t count) {
  if (!labels || !impl_->params.labels) throw lwv::PluginError("cuda renderer: new labels for a scene that had none");
  if (count != impl_->labels.count) throw lwv::PluginError("cuda renderer: new labels of another grid than the scene's");
  check(cudaMemcpy(impl_->labels.ptr, labels, count * sizeof(lwv::BranchId), cudaMemcpyHostToDevice), "uploading labels");
}

namespace {

// What the compact layout's filtered read of [0,1] becomes, normalized as VolumeView::normalize
// does (without its clamp, which the kernel applies): 8-bit codes t·255 are the values; 16-bit
// stored codes t·65535 are (value − min)·spread, i.e. t is already the normalized value.
void mapFilteredCodes(const lwv::VolumeView& v, const CodeSpread& codes, float& scale, float& offset) {
  const double span = v.maxValue - v.minValue;
  if (!codes.bytes) {
    scale = 1.f, offset = 0.f;
  } else {
    scale = span > 0 ? static_cast<float>(255.0 / span) : 0.f;
    offset = span > 0 ? static_cast<float>(-v.minValue / span) : 0.f;
  }
}

}  // namespace

void DeviceScene::releaseVolume() {
  auto& p = impl_->params;
  impl_->volume.release();
  impl_->gradients.release();
  impl_->labels.release();
  impl_->property.release();
  impl_->valueTable.release();
  p.volume = p.voxels = p.gradients = p.gradientVoxels = 0;
  p.labels = nullptr;
  p.property = nullptr;
  p.valueTable = nullptr;
}

void DeviceScene::uploadVolume(const rendering::SampledVolume& v, const VoxelSource& voxels) {
  releaseVolume();  // the previous scene's memory is free before this one is measured against it
  const std::size_t n = std::size_t{v.dims[0]} * v.dims[1] * v.dims[2];
  const bool compact = voxels.values == nullptr;
  const std::size_t scalarBytes = compact ? (voxels.codes.type == lwv::ScalarType::UInt8 ? 1 : 2) : sizeof(float);
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  const std::size_t needed = n * (scalarBytes + (v.property.empty() ? 0 : sizeof(float)) +
                                  (voxels.labels ? sizeof(unsigned short) : 0)) + (64u << 20);
  if (needed > freeBytes)
    throw lwv::PluginError("cuda renderer: not enough device memory for the volume: needs " +
                           std::to_string(needed >> 20) + " MiB, " + std::to_string(freeBytes >> 20) + " MiB free");
  auto& p = impl_->params;
  if (compact) {
    if (!voxels.table || voxels.codes.type == lwv::ScalarType::Float32 || voxels.codes.dims != v.dims)
      throw lwv::PluginError("cuda renderer: the compact layout needs 8- or 16-bit voxels and their table");
    const CodeSpread codes = spreadOf(voxels.codes);
    uploadCodes(impl_->volume, voxels.codes, codes, "uploading the volume");
    const std::vector<float> table = storedCodeTable(voxels.codes, codes, *voxels.table);
    impl_->valueTable.resize(table.size(), "allocating the value table");
    check(cudaMemcpy(impl_->valueTable.ptr, table.data(), table.size() * sizeof(float), cudaMemcpyHostToDevice),
          "uploading the value table");
    p.valueTable = impl_->valueTable.ptr;
    p.codeBytes = static_cast<int>(scalarBytes);
    mapFilteredCodes(voxels.codes, codes, p.valueScale, p.valueOffset);
  } else {
    upload3d(impl_->volume, voxels.values, v.dims, "uploading the volume");
    p.codeBytes = 0;
    p.valueScale = 1.f;
    p.valueOffset = 0.f;
  }
  p.volume = impl_->volume.texture;
  p.voxels = impl_->volume.pointTexture;
  if (voxels.labels) {
    impl_->labels.resize(n, "allocating labels");
    check(cudaMemcpy(impl_->labels.ptr, voxels.labels, n * sizeof(unsigned short), cudaMemcpyHostToDevice), "uploading labels");
    p.labels = impl_->labels.ptr;
  }
  if (!v.property.empty()) {
    impl_->property.resize(n, "allocating the property");
    check(cudaMemcpy(impl_->property.ptr, v.property.data(), n * sizeof(float), cudaMemcpyHostToDevice), "uploading the property");
    p.property = impl_->property.ptr;
  }
  impl_->scalarBytes = scalarBytes;
  const auto lo = lwv::boxLow(v.dims), hi = lwv::boxHigh(v.dims);
  for (int a = 0; a < 3; ++a) {
    p.dims[a] = v.dims[a];
    p.spacing[a] = v.spacing[a];
    p.invSpacing[a] = static_cast<float>(1.0 / v.spacing[a]);
    p.boxLo[a] = static_cast<float>(lo[a]);
    p.boxHi[a] = static_cast<float>(hi[a]);
  }
  p.voxel = static_cast<float>(std::min({v.spacing[0], v.spacing[1], v.spacing[2]}));
}

bool DeviceScene::uploadGradients(const std::vector<float>& g) {
  impl_->gradients.release();
  impl_->params.gradients = 0;
  impl_->params.gradientVoxels = 0;
  if (g.empty()) return false;
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  if (g.size() / 3 * sizeof(float4) + (64u << 20) > freeBytes) return false;  // shading takes them on the fly
  std::vector<float4> packed(g.size() / 3);
  for (std::size_t i = 0; i < packed.size(); ++i) packed[i] = make_float4(g[3 * i], g[3 * i + 1], g[3 * i + 2], 0.f);
  const lwv::Dims dims{impl_->params.dims[0], impl_->params.dims[1], impl_->params.dims[2]};
  upload3d(impl_->gradients, packed.data(), dims, "uploading gradients");
  impl_->params.gradients = impl_->gradients.texture;
  impl_->params.gradientVoxels = impl_->gradients.pointTexture;
  return true;
}

void DeviceScene::uploadTables(const rendering::TableCopy& t, const std::vector<lwv::BranchId>& rows, bool reshape) {
  auto& p = impl_->params;
  const bool all = reshape || rows.empty() || !impl_->table.array;
  if (all || t.corrected.size() != t.effective.size()) {
    impl_->table.release();
    impl_->corrected.release();
    const cudaChannelFormatDesc rgba = cudaCreateChannelDesc<float4>(), one = cudaCreateChannelDesc<float>();
    check(cudaMallocArray(&impl_->table.array, &rgba, t.bins, t.rows), "allocating the table");
    check(cudaMallocArray(&impl_->corrected.array, &one, t.bins, t.rows), "allocating the table");
    impl_->table.texture = makeTexture(impl_->table.array, true);
    impl_->corrected.texture = makeTexture(impl_->corrected.array, true);
  }
  p.table = impl_->table.texture;
  p.corrected = impl_->corrected.texture;
  p.rows = static_cast<int>(t.rows);
  p.bins = static_cast<int>(t.bins);
  p.transparentBelow = t.transparentBelow;
  // Corrected opacities are prepared by the host table only in interactive mode; else the exact
  // pow is used for every sample (preCorrected = −1 marks that).
  const std::vector<float>& corrected = t.corrected;
  impl_->hostCorrected.assign(t.effective.size(), -1.f);
  if (corrected.size() == t.effective.size()) impl_->hostCorrected = corrected;
  auto uploadRow = [&](std::size_t r) {
    check(cudaMemcpy2DToArray(impl_->table.array, 0, r, t.effective.data() + r * t.bins, t.bins * sizeof(float4),
                              t.bins * sizeof(float4), 1, cudaMemcpyHostToDevice),
          "uploading a table row");
    check(cudaMemcpy2DToArray(impl_->corrected.array, 0, r, impl_->hostCorrected.data() + r * t.bins, t.bins * sizeof(float),
                              t.bins * sizeof(float), 1, cudaMemcpyHostToDevice),
          "uploading a table row");
    ++impl_->rowsUploaded;
  };
  if (all) {
    for (std::size_t r = 0; r < t.rows; ++r) uploadRow(r);
  } else {
    for (lwv::BranchId r : rows)
      if (r < t.rows) uploadRow(r);
  }
  std::vector<float> silhouette(t.rows);
  for (std::size_t r = 0; r < t.rows; ++r) silhouette[r] = std::clamp(t.styles[r].silhouette, 0.f, 1.f);
  impl_->silhouette.resize(t.rows, "allocating silhouettes");
  check(cudaMemcpy(impl_->silhouette.ptr, silhouette.data(), t.rows * sizeof(float), cudaMemcpyHostToDevice), "uploading silhouettes");
  p.silhouette = impl_->silhouette.ptr;
  uploadWidgets(t);
}

namespace {

// A widget as the kernels read it (kWidgetFloats floats; the order of lwv::widgetShapeWeight's
// arguments, then colour and opacity).
void packWidget(const lwv::TransferWidget2D& w, std::vector<float>& out) {
  const float packed[kWidgetFloats] = {w.shape == lwv::TransferWidget2D::Shape::Rectangle ? 0.f : 1.f,
                                       w.x0, w.x1, w.topX0, w.topX1, w.y0, w.y1, w.color[0], w.color[1], w.color[2], w.opacity, 0.f};
  out.insert(out.end(), packed, packed + kWidgetFloats);
}

}  // namespace

void DeviceScene::uploadWidgets(const rendering::TableCopy& t) {
  auto& p = impl_->params;
  p.transparentBelow = t.transparentBelow;  // widgets may make lower values visible
  p.widgetCount = static_cast<int>(t.widgets.size());
  auto put = [](auto& buffer, const auto& host, const char* what) {
    buffer.resize(host.size(), what);
    check(cudaMemcpy(buffer.ptr, host.data(), host.size() * sizeof(host[0]), cudaMemcpyHostToDevice), what);
  };
  if (t.rows) {  // the rows' style factors: widgets and lit-sphere styles take them
    put(impl_->brightness, t.brightness, "uploading styles");
    put(impl_->keep, t.keep, "uploading styles");
    p.brightness = impl_->brightness.ptr;
    p.keep = impl_->keep.ptr;
  }
  if (t.widgets.empty() || t.rows == 0) {
    p.widgetCount = 0;
    return;
  }
  std::vector<float> packed;
  for (const auto& w : t.widgets) packWidget(w, packed);
  put(impl_->widgets, packed, "uploading 2-D widgets");
  std::vector<unsigned> mask(t.widgetMask.begin(), t.widgetMask.end());
  mask.resize(t.rows, 0u);
  put(impl_->widgetMask, mask, "uploading 2-D widget masks");
  p.widgets = impl_->widgets.ptr;
  p.widgetMask = impl_->widgetMask.ptr;
}

void DeviceScene::uploadLitSpheres(const rendering::TableCopy& t) {
  auto& p = impl_->params;
  p.litSphere = nullptr;
  p.litSphereRows = 0;
  if (t.sphereMaps.empty() || t.litSphere.empty()) return;
  std::vector<float> maps;
  for (const auto& m : t.sphereMaps) maps.insert(maps.end(), m.rgba.begin(), m.rgba.end());
  impl_->sphereMaps.resize(maps.size(), "allocating sphere maps");
  check(cudaMemcpy(impl_->sphereMaps.ptr, maps.data(), maps.size() * sizeof(float), cudaMemcpyHostToDevice), "uploading sphere maps");
  std::vector<int> rows(t.litSphere.begin(), t.litSphere.end());
  impl_->litSphere.resize(rows.size(), "allocating styles");
  check(cudaMemcpy(impl_->litSphere.ptr, rows.data(), rows.size() * sizeof(int), cudaMemcpyHostToDevice), "uploading styles");
  p.sphereMaps = impl_->sphereMaps.ptr;
  p.sphereSize = static_cast<int>(t.sphereMaps.front().width);
  p.litSphere = impl_->litSphere.ptr;
  p.litSphereRows = static_cast<int>(rows.size());
}

void DeviceScene::uploadOccupancy(const rendering::OccupancyGrid& grid) {
  const auto& b = grid.bricks();
  const std::size_t n = static_cast<std::size_t>(b[0] * b[1] * b[2]);
  std::vector<unsigned char> bytes(n);
  for (long long z = 0; z < b[2]; ++z)
    for (long long y = 0; y < b[1]; ++y)
      for (long long x = 0; x < b[0]; ++x) bytes[x + b[0] * (y + b[1] * z)] = grid.occupied(x, y, z) ? 1 : 0;
  impl_->occupancy.resize(n, "allocating the occupancy grid");
  check(cudaMemcpy(impl_->occupancy.ptr, bytes.data(), n, cudaMemcpyHostToDevice), "uploading the occupancy grid");
  impl_->params.occupancy = impl_->occupancy.ptr;
  for (int a = 0; a < 3; ++a) impl_->params.bricks[a] = b[a];
}

lwv::Image DeviceScene::render(const FrameSettings& frame, std::uint64_t& samples, double& milliseconds) {
  Impl& m = *impl_;
  m.setFrame(frame, frame.viewport);
  const std::size_t pixels = std::size_t{frame.viewport.width} * frame.viewport.height;
  m.image.reserve(pixels, "allocating the image");
  check(cudaMemset(m.counter.ptr, 0, sizeof(unsigned long long)), "clearing a counter");
  check(cudaEventRecord(m.start), "recording an event");
  launchRender(m.params, m.image.ptr, m.counter.ptr);
  check(cudaGetLastError(), "launching the render kernel");
  check(cudaEventRecord(m.stop), "recording an event");
  check(cudaEventSynchronize(m.stop), "rendering");
  float ms = 0;
  check(cudaEventElapsedTime(&ms, m.start, m.stop), "timing");
  milliseconds = ms;
  m.imageOnHost.reserve(4 * pixels, "allocating the image on the host");
  check(cudaMemcpy(m.imageOnHost.ptr, m.image.ptr, pixels * sizeof(float4), cudaMemcpyDeviceToHost), "reading the image");
  lwv::Image image;
  image.width = frame.viewport.width, image.height = frame.viewport.height;
  image.rgba.assign(m.imageOnHost.ptr, m.imageOnHost.ptr + 4 * pixels);
  unsigned long long count = 0;
  check(cudaMemcpy(&count, m.counter.ptr, sizeof count, cudaMemcpyDeviceToHost), "reading a counter");
  samples = count;
  return image;
}

std::vector<lwv::RayTrace> DeviceScene::trace(const FrameSettings& frame, const std::vector<lwv::PixelPoint>& pixels) {
  Impl& m = *impl_;
  std::vector<lwv::RayTrace> traces(pixels.size());
  if (pixels.empty()) return traces;
  m.setFrame(frame, frame.viewport);
  // Capacity: the longest possible path through the box, in steps.
  double diagonal = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = (m.params.boxHi[a] - m.params.boxLo[a]) * m.params.spacing[a];
    diagonal += e * e;
  }
  const int capacity = static_cast<int>(std::ceil(std::sqrt(diagonal) / m.params.delta)) + 2;
  std::vector<double> host(2 * pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) host[2 * i] = pixels[i].x, host[2 * i + 1] = pixels[i].y;
  const std::size_t stride = static_cast<std::size_t>(capacity) * kTraceFloats;  // floats per ray on the device
  m.tracePixels.reserve(host.size(), "allocating trace input");
  m.traceSamples.reserve(pixels.size() * stride, "allocating trace output");
  m.traceLengths.reserve(pixels.size(), "allocating trace output");
  check(cudaMemcpy(m.tracePixels.ptr, host.data(), host.size() * sizeof(double), cudaMemcpyHostToDevice), "uploading pixels");
  DeviceParams p = m.params;
  p.tracePixels = m.tracePixels.ptr;
  p.traceCount = static_cast<int>(pixels.size());
  p.traceCapacity = capacity;
  p.traceOut = m.traceSamples.ptr;
  p.traceLengths = m.traceLengths.ptr;
  launchTrace(p);
  check(cudaGetLastError(), "launching the trace kernel");
  std::vector<int> counts(pixels.size());
  check(cudaMemcpy(counts.data(), m.traceLengths.ptr, counts.size() * sizeof(int), cudaMemcpyDeviceToHost), "reading traces");
  // Only the samples taken come back: each ray's first `longest` of its capacity (a ray ends early
  // where it is opaque; the capacity is the box's diagonal — 7 MB a stroke's inference on the bonsai).
  const std::size_t longest = static_cast<std::size_t>(std::max(0, *std::max_element(counts.begin(), counts.end())));
  const std::size_t taken = longest * kTraceFloats;
  if (taken > 0) {
    m.traceOnHost.reserve(pixels.size() * taken, "allocating traces on the host");
    check(cudaMemcpy2D(m.traceOnHost.ptr, taken * sizeof(float), m.traceSamples.ptr, stride * sizeof(float), taken * sizeof(float),
                       pixels.size(), cudaMemcpyDeviceToHost),
          "reading traces");
  }
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    traces[i].pixel = pixels[i];
    traces[i].samples.reserve(static_cast<std::size_t>(std::max(0, counts[i])));
    const float* s = m.traceOnHost.ptr + i * taken;
    for (int k = 0; k < counts[i]; ++k, s += kTraceFloats)
      traces[i].samples.push_back({s[0], s[1], s[2], s[3], static_cast<lwv::BranchId>(s[4]), {s[5], s[6], s[7]}});
  }
  return traces;
}

std::uint64_t DeviceScene::freeMemory() const {
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  return freeBytes;
}

std::uint64_t DeviceScene::voxelBytes() const {
  const std::uint64_t n = std::uint64_t(impl_->params.dims[0]) * impl_->params.dims[1] * impl_->params.dims[2];
  const bool labels = impl_->params.labels != nullptr, property = impl_->params.property != nullptr;
  const bool gradients = impl_->params.gradients != 0;
  return n * (impl_->scalarBytes + (labels ? 2 : 0) + (property ? 4 : 0) + (gradients ? 16 : 0)) +
         impl_->valueTable.count * sizeof(float);
}

std::uint64_t DeviceScene::takeRowsUploaded() {
  const std::uint64_t n = impl_->rowsUploaded;
  impl_->rowsUploaded = 0;
  return n;
}

}  // namespace lwv::cuda
