#include "core/io/nifti_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>

#include <nifti2_io.h>

#include "core/common/input_error.hpp"
#include "core/io/gzip.hpp"
#include "core/io/real_values.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace {

namespace fs = std::filesystem;

struct NiftiFree {
  void operator()(nifti_image* image) const { nifti_image_free(image); }
};
using NiftiImage = std::unique_ptr<nifti_image, NiftiFree>;

std::optional<StoredType> storedTypeOf(int datatype) {
  switch (datatype) {
    case DT_UINT8: return StoredType::UInt8;
    case DT_INT8: return StoredType::Int8;
    case DT_UINT16: return StoredType::UInt16;
    case DT_INT16: return StoredType::Int16;
    case DT_UINT32: return StoredType::UInt32;
    case DT_INT32: return StoredType::Int32;
    case DT_UINT64: return StoredType::UInt64;
    case DT_INT64: return StoredType::Int64;
    case DT_FLOAT32: return StoredType::Float32;
    case DT_FLOAT64: return StoredType::Float64;
    default: return std::nullopt;
  }
}

NiftiImage readHeader(const fs::path& file, const std::string& what) {
  // The library reports on stderr; lwv reports one line itself.
  nifti_set_debug_level(0);
  NiftiImage image(nifti_image_read(file.c_str(), 0));
  if (!image) throw InputError(what, "not a readable NIfTI-1, NIfTI-2 or Analyze header");
  return image;
}

lwv::Dims gridOf(const nifti_image& h, const std::string& what) {
  for (int axis = 5; axis <= 7; ++axis)
    if (h.dim[0] >= axis && h.dim[axis] > 1)
      throw InputError(what, std::to_string(h.dim[0]) + "-D image (dimension " + std::to_string(axis) + " has " +
                                 std::to_string(h.dim[axis]) + " entries): lwv reads 3-D volumes and 4-D frames");
  lwv::Dims dims{};
  const std::int64_t n[3] = {h.nx, h.ny, h.nz};
  for (int axis = 0; axis < 3; ++axis) {
    if (n[axis] < 1 || n[axis] > std::int64_t{0x7fffffff})
      throw InputError(what, "dimension " + std::to_string(axis) + " is " + std::to_string(n[axis]));
    dims[axis] = static_cast<std::uint32_t>(n[axis]);
  }
  checkedVoxelCount(dims, what);
  return dims;
}

std::int64_t frameOf(const nifti_image& h, const VolumeReadOptions& options, const std::string& what) {
  const std::int64_t frames = std::max<std::int64_t>(h.nt, 1);
  if (!options.frame) {
    if (frames > 1)
      throw InputError(what, "4-D image of " + std::to_string(frames) + " frames: choose one with --frame 0.." +
                                 std::to_string(frames - 1));
    return 0;
  }
  if (*options.frame >= static_cast<std::uint64_t>(frames))
    throw InputError(what, "--frame " + std::to_string(*options.frame) + " is past its " + std::to_string(frames) +
                               " frame" + (frames == 1 ? "" : "s"));
  return static_cast<std::int64_t>(*options.frame);
}

/// The whole data the header promises (every frame) must be in the file, before anything of its
/// size is allocated.
void checkDataSize(const nifti_image& h, std::uint64_t voxels, const std::string& what) {
  const fs::path data = h.iname ? fs::path(h.iname) : fs::path();
  std::error_code ec;
  const auto size = fs::file_size(data, ec);
  if (ec) throw InputError(what, "its data file " + data.string() + " cannot be read");
  const std::uint64_t frames = static_cast<std::uint64_t>(std::max<std::int64_t>(h.nt, 1));
  const std::uint64_t expected = voxels * frames * static_cast<std::uint64_t>(h.nbyper);
  if (h.iname_offset < 0) throw InputError(what, "negative data offset (vox_offset)");
  const auto offset = static_cast<std::uint64_t>(h.iname_offset);
  if (nifti_is_gzfile(h.iname)) {
    checkInflatable(size, expected, what);
  } else if (offset > size || size - offset < expected) {
    throw InputError(what, "truncated: " + std::to_string(offset > size ? 0 : size - offset) +
                               " data bytes, the header promises " + std::to_string(expected));
  }
}

std::array<double, 3> spacingOf(const nifti_image& h) {
  // pixdim may be negative in old files (Analyze's flips); the sign is the orientation's.
  return {std::abs(h.dx), std::abs(h.dy), std::abs(h.dz)};
}

LinearMap scalingOf(const nifti_image& h) {
  // As nibabel: a slope of 0 or a non-finite one means "no scaling".
  if (h.scl_slope == 0.0 || !std::isfinite(h.scl_slope)) return {};
  return {h.scl_slope, std::isfinite(h.scl_inter) ? h.scl_inter : 0.0};
}

/// The sform where given, else the qform; NIfTI's RAS+ world turned into LPS.
Orientation orientationOf(const nifti_image& h) {
  Orientation o;
  const nifti_dmat44* m = h.sform_code > 0 ? &h.sto_xyz : (h.qform_code > 0 ? &h.qto_xyz : nullptr);
  if (!m) return o;
  constexpr double kToLps[3] = {-1.0, -1.0, 1.0};
  for (int a = 0; a < 3; ++a) {
    const double length = std::hypot(m->m[0][a], m->m[1][a], m->m[2][a]);
    if (!(length > 0.0) || !std::isfinite(length)) return Orientation{};
    for (int r = 0; r < 3; ++r) o.direction[3 * a + r] = kToLps[r] * m->m[r][a] / length;
  }
  for (int r = 0; r < 3; ++r) o.origin[r] = kToLps[r] * m->m[r][3];
  for (double x : o.origin)
    if (!std::isfinite(x)) return Orientation{};
  o.patient = true;
  return o;
}

}  // namespace

Volume readNifti(const fs::path& file, const VolumeReadOptions& options, const std::string& what) {
  NiftiImage header = readHeader(file, what);
  const nifti_image& h = *header;
  const auto stored = storedTypeOf(h.datatype);
  if (!stored)
    throw InputError(what, std::string("unsupported NIfTI datatype ") + nifti_datatype_string(h.datatype) +
                               " (lwv reads scalar integers and floats)");
  if (static_cast<std::size_t>(h.nbyper) != bytesPerValue(*stored))
    throw InputError(what, "bytes per voxel do not match the datatype");
  const lwv::Dims dims = gridOf(h, what);
  const std::int64_t frame = frameOf(h, options, what);
  const std::uint64_t voxels = lwv::voxelCount(dims);
  checkDataSize(h, voxels, what);

  const std::uint64_t size = voxels * bytesPerValue(*stored);
  memory::ensureFits(what, "reading the voxels", size);
  // The library's own memory (malloc): it frees the buffer, and clears the pointer, when a read
  // fails — a buffer of ours (a std::vector's) was then freed by it and again by us (the fuzzer's
  // alloc-dealloc mismatch and double free on a truncated .nii.gz).
  struct FreeWithFree {
    void operator()(void* p) const { std::free(p); }
  };
  void* data = std::malloc(std::max<std::uint64_t>(size, 1));
  if (!data) throw std::bad_alloc();
  const std::int64_t keep[8] = {0, -1, -1, -1, frame, 0, 0, 0};
  const std::int64_t got = nifti_read_collapsed_image(header.get(), keep, &data);
  const std::unique_ptr<void, FreeWithFree> owned(data);  // null where the library freed it
  if (got != static_cast<std::int64_t>(size)) throw InputError(what, "truncated or unreadable image data");

  const LinearMap scaling = scalingOf(h);
  const std::span<const std::byte> bytes(static_cast<const std::byte*>(owned.get()), size);
  RealVoxels real = toRealValues(bytes, *stored, std::span<const LinearMap>(&scaling, 1), voxels, what);
  Volume v;
  v.dims = dims;
  v.type = real.type;
  v.bytes = std::move(real.bytes);
  v.spacing = spacingOf(h);
  v.orientation = orientationOf(h);
  return v;
}

}  // namespace lwv::kernel
