#include "bundle/bricked_array.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>

#include <zstd.h>

#include "core/common/input_error.hpp"
#include "core/io/checksum.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::bricks {

namespace {

constexpr std::size_t kHeaderBytes = 4 + 4 + 8, kEntryBytes = 8 + 4;

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
template <typename T>
T get(std::string_view in, std::size_t at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof value);
  return value;
}

unsigned threadsOf(unsigned asked) { return asked ? asked : topology::topologyThreads(); }

/// Calls row(globalVoxel, localVoxel, length) for each x-row of the brick.
template <typename F>
void forEachRow(const BrickGrid& g, std::uint64_t brick, F&& row) {
  std::array<std::uint32_t, 3> o, s;
  g.extent(brick, o, s);
  std::size_t local = 0;
  for (std::uint32_t z = 0; z < s[2]; ++z)
    for (std::uint32_t y = 0; y < s[1]; ++y, local += s[0])
      row(lwv::voxelIndex(g.dims, o[0], o[1] + y, o[2] + z), local, s[0]);
}

std::size_t voxelsOf(const BrickGrid& g, std::uint64_t brick) {
  std::array<std::uint32_t, 3> o, s;
  g.extent(brick, o, s);
  return std::size_t{s[0]} * s[1] * s[2];
}

/// The brick's elements, shuffled: byte k of element i at k · n + i.
// The shuffle of one row of `length` elements of `Size` bytes, and its inverse: with the size a
// constant the compiler unrolls the byte loop (with it a run-time value, the shuffle took as long
// as zstd on the segment and label arrays).
template <std::size_t Size>
void shuffleRow(const std::byte* src, std::size_t length, std::byte* out, std::size_t n, std::size_t local) {
  for (std::size_t i = 0; i < length; ++i)
    for (std::size_t k = 0; k < Size; ++k) out[k * n + local + i] = src[i * Size + k];
}

template <std::size_t Size>
void unshuffleRow(const std::byte* in, std::size_t length, std::byte* dst, std::size_t n, std::size_t local) {
  for (std::size_t i = 0; i < length; ++i)
    for (std::size_t k = 0; k < Size; ++k) dst[i * Size + k] = in[k * n + local + i];
}

void gather(const BrickGrid& g, std::uint64_t brick, const std::byte* data, std::size_t size, std::vector<std::byte>& out) {
  const std::size_t n = voxelsOf(g, brick);
  out.resize(n * size);
  forEachRow(g, brick, [&](std::size_t global, std::size_t local, std::size_t length) {
    const std::byte* src = data + global * size;
    switch (size) {
      case 1: return static_cast<void>(std::memcpy(out.data() + local, src, length));
      case 2: return shuffleRow<2>(src, length, out.data(), n, local);
      case 4: return shuffleRow<4>(src, length, out.data(), n, local);
      case 8: return shuffleRow<8>(src, length, out.data(), n, local);
      default:
        for (std::size_t i = 0; i < length; ++i)
          for (std::size_t k = 0; k < size; ++k) out[k * n + local + i] = src[i * size + k];
    }
  });
}

void scatter(const BrickGrid& g, std::uint64_t brick, const std::byte* in, std::size_t size, std::byte* data) {
  const std::size_t n = voxelsOf(g, brick);
  forEachRow(g, brick, [&](std::size_t global, std::size_t local, std::size_t length) {
    std::byte* dst = data + global * size;
    switch (size) {
      case 1: return static_cast<void>(std::memcpy(dst, in + local, length));
      case 2: return unshuffleRow<2>(in, length, dst, n, local);
      case 4: return unshuffleRow<4>(in, length, dst, n, local);
      case 8: return unshuffleRow<8>(in, length, dst, n, local);
      default:
        for (std::size_t i = 0; i < length; ++i)
          for (std::size_t k = 0; k < size; ++k) dst[i * size + k] = in[k * n + local + i];
    }
  });
}

/// The checked table of a payload: where each brick's frame starts and its CRC.
struct Table {
  std::vector<std::uint64_t> offset, size;
  std::vector<std::uint32_t> crc;
};

Table tableOf(std::string_view payload, std::size_t elementSize, const BrickGrid& g, const std::string& tag,
              const std::string& what) {
  const auto corrupt = [&](const std::string& why) { return InputError(what, "corrupt: section '" + tag + "' " + why); };
  if (payload.size() < kHeaderBytes) throw corrupt("is cut off");
  if (get<std::uint32_t>(payload, 0) != elementSize) throw corrupt("holds elements of another size");
  if (get<std::uint32_t>(payload, 4) != g.edge) throw corrupt("has bricks of another size");
  const auto count = get<std::uint64_t>(payload, 8);
  if (count != g.bricks()) throw corrupt("has the wrong brick count");
  if ((payload.size() - kHeaderBytes) / kEntryBytes < count) throw corrupt("is cut off in its brick table");
  Table t;
  t.offset.resize(count), t.size.resize(count), t.crc.resize(count);
  std::uint64_t at = kHeaderBytes + count * kEntryBytes;
  for (std::uint64_t b = 0; b < count; ++b) {
    const std::size_t entry = kHeaderBytes + b * kEntryBytes;
    t.size[b] = get<std::uint64_t>(payload, entry);
    t.crc[b] = get<std::uint32_t>(payload, entry + 8);
    if (t.size[b] > payload.size() - at) throw corrupt("has a brick past its end");
    t.offset[b] = at;
    at += t.size[b];
  }
  if (at != payload.size()) throw corrupt("has bytes after its last brick");
  return t;
}

void decodeOne(std::string_view payload, const Table& t, std::uint64_t b, std::size_t expected, std::byte* out,
               ZSTD_DCtx* context, const std::string& tag, const std::string& what) {
  const char* frame = payload.data() + t.offset[b];
  if (crc32Of(frame, t.size[b]) != t.crc[b])
    throw InputError(what, "corrupt: checksum mismatch in section '" + tag + "' (brick " + std::to_string(b) + ")");
  if (ZSTD_getFrameContentSize(frame, t.size[b]) != expected)
    throw InputError(what, "corrupt: brick " + std::to_string(b) + " of section '" + tag + "' has the wrong size");
  const std::size_t got = ZSTD_decompressDCtx(context, out, expected, frame, t.size[b]);
  if (ZSTD_isError(got) || got != expected)
    throw InputError(what, "corrupt: brick " + std::to_string(b) + " of section '" + tag + "' does not decompress");
}

struct DContext {
  ZSTD_DCtx* context = ZSTD_createDCtx();
  std::vector<std::byte> brick;
  DContext() {
    if (!context) throw std::bad_alloc();
  }
  ~DContext() { ZSTD_freeDCtx(context); }
  DContext(const DContext&) = delete;
  DContext& operator=(const DContext&) = delete;
};

struct Compressor {
  ZSTD_CCtx* context = ZSTD_createCCtx();
  std::vector<std::byte> brick;
  std::vector<char> frame;
  Compressor() {
    if (!context) throw std::bad_alloc();
  }
  ~Compressor() { ZSTD_freeCCtx(context); }
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
};

}  // namespace

BrickGrid::BrickGrid(const lwv::Dims& d, std::uint32_t e) : dims(d), edge(e) {
  for (int a = 0; a < 3; ++a) count[a] = (std::uint64_t{d[a]} + e - 1) / e;
}

void BrickGrid::extent(std::uint64_t brick, std::array<std::uint32_t, 3>& origin, std::array<std::uint32_t, 3>& size) const {
  const std::uint64_t at[3] = {brick % count[0], brick / count[0] % count[1], brick / (count[0] * count[1])};
  for (int a = 0; a < 3; ++a) {
    origin[a] = static_cast<std::uint32_t>(at[a] * edge);
    size[a] = std::min(edge, dims[a] - origin[a]);
  }
}

std::string encode(const void* data, std::size_t elementSize, const lwv::Dims& dims, const EncodeOptions& options) {
  const BrickGrid g(dims, options.edge);
  std::vector<std::string> frames(g.bricks());
  const auto* bytes = static_cast<const std::byte*>(data);
  topology::forEachChunk(g.bricks(), 1, threadsOf(options.threads), [&](std::uint64_t b0, std::uint64_t b1) {
    // Each thread's context and buffers are kept across bricks and calls: sizing a buffer
    // zero-fills it, and fresh pages fault (they took more time than zstd itself).
    thread_local Compressor c;
    for (std::uint64_t b = b0; b < b1; ++b) {
      gather(g, b, bytes, elementSize, c.brick);
      c.frame.resize(std::max(c.frame.size(), ZSTD_compressBound(c.brick.size())));
      const std::size_t size =
          ZSTD_compressCCtx(c.context, c.frame.data(), c.frame.size(), c.brick.data(), c.brick.size(), options.level);
      if (ZSTD_isError(size)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(size));
      frames[b].assign(c.frame.data(), size);
    }
  });
  std::string out;
  std::uint64_t total = 0;
  for (const auto& f : frames) total += f.size();
  out.reserve(kHeaderBytes + frames.size() * kEntryBytes + total);
  put(out, static_cast<std::uint32_t>(elementSize));
  put(out, g.edge);
  put(out, static_cast<std::uint64_t>(frames.size()));
  for (const auto& f : frames) {
    put(out, static_cast<std::uint64_t>(f.size()));
    put(out, crc32Of(f.data(), f.size()));
  }
  for (auto& f : frames) {
    out += f;
    std::string().swap(f);
  }
  return out;
}

std::uint32_t tableCrc(std::string_view payload) {
  std::size_t table = std::min(payload.size(), kHeaderBytes);
  if (payload.size() >= kHeaderBytes) {
    const auto count = get<std::uint64_t>(payload, 8);
    const std::uint64_t room = (payload.size() - kHeaderBytes) / kEntryBytes;
    table = kHeaderBytes + static_cast<std::size_t>(std::min(count, room)) * kEntryBytes;
  }
  return crc32Of(payload.data(), table);
}

void decode(std::string_view payload, void* out, std::size_t elementSize, const lwv::Dims& dims, const std::string& tag,
            const std::string& what, unsigned threads, std::uint32_t edge) {
  const BrickGrid g(dims, edge);
  const Table t = tableOf(payload, elementSize, g, tag, what);
  auto* bytes = static_cast<std::byte*>(out);
  topology::forEachChunk(g.bricks(), 1, threadsOf(threads), [&](std::uint64_t b0, std::uint64_t b1) {
    thread_local DContext d;  // kept across bricks and calls, as encode's
    for (std::uint64_t b = b0; b < b1; ++b) {
      d.brick.resize(voxelsOf(g, b) * elementSize);
      decodeOne(payload, t, b, d.brick.size(), d.brick.data(), d.context, tag, what);
      scatter(g, b, d.brick.data(), elementSize, bytes);
    }
  });
}

std::vector<std::byte> decodeBrick(std::string_view payload, std::uint64_t brick, std::size_t elementSize,
                                   const lwv::Dims& dims, const std::string& tag, const std::string& what) {
  const BrickGrid g(dims);
  const Table t = tableOf(payload, elementSize, g, tag, what);
  if (brick >= g.bricks()) throw InputError(what, "no brick " + std::to_string(brick) + " in section '" + tag + "'");
  const std::size_t n = voxelsOf(g, brick);
  std::vector<std::byte> shuffled(n * elementSize), out(n * elementSize);
  const DContext context;
  decodeOne(payload, t, brick, shuffled.size(), shuffled.data(), context.context, tag, what);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < elementSize; ++k) out[i * elementSize + k] = shuffled[k * n + i];
  return out;
}

std::string encodeList(const void* data, std::size_t elementSize, std::size_t count, const EncodeOptions& options) {
  if (count > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("bundle list of more than 2^32 elements");
  EncodeOptions list = options;
  list.edge = kListBrick;
  std::string out;
  put(out, static_cast<std::uint64_t>(count));
  if (count > 0) out += encode(data, elementSize, {static_cast<std::uint32_t>(count), 1, 1}, list);
  return out;
}

std::string decodeList(std::string_view payload, std::size_t elementSize, std::uint64_t maxCount, const std::string& tag,
                       const std::string& what) {
  if (payload.size() < 8) throw InputError(what, "corrupt: section '" + tag + "' is cut off");
  const auto count = get<std::uint64_t>(payload, 0);
  if (count > maxCount || count > std::numeric_limits<std::uint32_t>::max())
    throw InputError(what, "corrupt: section '" + tag + "' has too many elements");
  std::string out(count * elementSize, '\0');
  if (count == 0) {
    if (payload.size() != 8) throw InputError(what, "corrupt: section '" + tag + "' has bytes after its end");
    return out;
  }
  decode(payload.substr(8), out.data(), elementSize, {static_cast<std::uint32_t>(count), 1, 1}, tag, what, 0, kListBrick);
  return out;
}

}  // namespace lwv::kernel::bricks
