#include "bundle/susan_cache.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>


#include "core/common/input_error.hpp"
#include "core/io/checksum.hpp"
#include "core/common/log.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'L', 'W', 'V', 'S', 'U', 'S', 'A', 'N'};
constexpr std::uint32_t kVersion = 1;

#pragma pack(push, 1)
struct CacheHeader {  // then `voxels` response bytes
  char magic[8];
  std::uint32_t version;
  std::uint32_t voxelCrc;     ///< of the bundle's voxel bytes: a cache of another volume is ignored
  std::uint64_t voxels;
  double radius, threshold, k, maxResponse;
  std::uint32_t responseCrc;  ///< of the response bytes: a damaged cache is ignored
  std::uint32_t pad;
};
#pragma pack(pop)

fs::path cacheFolder() {
  if (const char* dir = std::getenv("LWV_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "lwv";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "lwv";
  return {};
}

/// The cached field, when `file` holds one for these voxels and parameters.
std::optional<SusanField> readCache(const fs::path& file, std::uint32_t voxelCrc, std::uint64_t voxels, const SusanParams& params) {
  std::string bytes;
  try {
    bytes = readBoundedFile(file, sizeof(CacheHeader) + voxels);
  } catch (const InputError&) {
    return std::nullopt;  // none there (or not readable): computed anew
  }
  CacheHeader h{};
  if (bytes.size() != sizeof h + voxels) return std::nullopt;
  std::memcpy(&h, bytes.data(), sizeof h);
  const SusanParams stored{h.radius, h.threshold, h.k};
  if (std::memcmp(h.magic, kMagic, 8) != 0 || h.version != kVersion || h.voxelCrc != voxelCrc || h.voxels != voxels ||
      !(stored == params) || !std::isfinite(h.maxResponse) || crc32Of(bytes.data() + sizeof h, voxels) != h.responseCrc)
    return std::nullopt;
  SusanField f;
  f.params = params;
  f.maxResponse = h.maxResponse;
  f.response.assign(bytes.begin() + sizeof h, bytes.end());
  return f;
}

void writeCache(const fs::path& file, const SusanField& f, std::uint32_t voxelCrc) {
  CacheHeader h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion;
  h.voxelCrc = voxelCrc;
  h.voxels = f.response.size();
  h.radius = f.params.radius, h.threshold = f.params.threshold, h.k = f.params.k, h.maxResponse = f.maxResponse;
  h.responseCrc = crc32Of(f.response.data(), f.response.size());
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  OutputFile out(file);
  out.write({reinterpret_cast<const char*>(&h), sizeof h});
  out.write({reinterpret_cast<const char*>(f.response.data()), f.response.size()});
  out.commit();
}

}  // namespace

std::vector<fs::path> susanCachePaths(const fs::path& file) {
  std::vector<fs::path> paths{fs::path(file.string() + ".susan")};
  if (const fs::path folder = cacheFolder(); !folder.empty()) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(file, ec);
    const auto key = std::hash<std::string>{}((ec ? file : absolute).lexically_normal().string());
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016zx", key);
    paths.push_back(folder / (file.filename().string() + "-" + hex + ".susan"));
  }
  return paths;
}

const SusanField& ensureSusan(Bundle& b, const fs::path& file, const SusanParams& params) {
  if (b.susan && b.susan->params == params) return *b.susan;
  const std::uint32_t voxelCrc = crc32Of(b.volume.bytes.data(), b.volume.bytes.size());
  const auto paths = susanCachePaths(file);
  for (const auto& path : paths)
    if (auto cached = readCache(path, voxelCrc, b.volume.size(), params)) return *(b.susan = std::move(cached));
  b.susan = computeSusan(b.volume, params);
  for (const auto& path : paths) {
    try {
      writeCache(path, *b.susan, voxelCrc);
      break;
    } catch (const InputError& e) {
      logger()->debug("SUSAN cache not written: {}", e.what());  // the next place, or none: it is only a cache
    }
  }
  return *b.susan;
}

}  // namespace lwv::kernel
