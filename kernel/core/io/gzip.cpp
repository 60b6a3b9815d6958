#include "core/io/gzip.hpp"

#include <fstream>

#include <zlib.h>

#include "core/common/input_error.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace {

struct Inflater {
  z_stream stream{};
  Inflater() {
    // 15 + 32: accept both gzip and zlib headers.
    if (inflateInit2(&stream, 15 + 32) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");
  }
  ~Inflater() { inflateEnd(&stream); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
};

}  // namespace

std::vector<std::byte> inflateFile(const std::filesystem::path& file, std::uint64_t offset,
                                   std::uint64_t expectedBytes, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(what, "cannot open " + file.string());
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in) throw InputError(what, "truncated: no data at byte " + std::to_string(offset));

  memory::ensureFits(what, "reading the voxels", expectedBytes);
  std::vector<std::byte> out(expectedBytes);
  std::vector<unsigned char> chunk(1 << 18);
  unsigned char overflow[64];
  Inflater z;
  std::uint64_t produced = 0;
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (z.stream.avail_in == 0) {
      in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size()));
      const auto got = static_cast<uInt>(in.gcount());
      if (got == 0)
        throw InputError(what, "truncated: compressed data ends after " + std::to_string(produced) +
                                   " of " + std::to_string(expectedBytes) + " bytes");
      z.stream.next_in = chunk.data();
      z.stream.avail_in = got;
    }
    const bool full = produced == expectedBytes;
    const std::uint64_t room = expectedBytes - produced;
    z.stream.next_out = full ? overflow : reinterpret_cast<unsigned char*>(out.data()) + produced;
    z.stream.avail_out = full ? sizeof overflow : static_cast<uInt>(std::min<std::uint64_t>(room, 1u << 30));
    const uInt before = z.stream.avail_out;
    status = inflate(&z.stream, Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
      throw InputError(what, std::string("corrupt compressed data (zlib: ") +
                                 (z.stream.msg ? z.stream.msg : "error") + ")");
    const uInt written = before - z.stream.avail_out;
    if (full && written > 0)
      throw InputError(what, "decompressed data is larger than the expected " + std::to_string(expectedBytes) +
                                 " bytes");
    produced += written;
    if (status == Z_BUF_ERROR && z.stream.avail_in != 0 && written == 0)
      throw InputError(what, "corrupt compressed data");
  }
  if (produced != expectedBytes)
    throw InputError(what, "truncated: decompressed to " + std::to_string(produced) + " bytes, expected " +
                               std::to_string(expectedBytes));
  return out;
}

void checkInflatable(std::uint64_t compressedBytes, std::uint64_t expectedBytes, const std::string& what) {
  constexpr std::uint64_t kMaxRatio = 1032;
  if (expectedBytes / kMaxRatio > compressedBytes + 64)
    throw InputError(what, "truncated: " + std::to_string(compressedBytes) + " compressed bytes cannot hold the " +
                               std::to_string(expectedBytes) + " bytes the header promises");
}

}  // namespace lwv::kernel
