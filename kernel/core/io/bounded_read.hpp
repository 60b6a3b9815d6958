// The one reader of every JSON and text input (sessions, transfer functions, 2-D widgets, gallery
// candidates, styles' autosaves): whole regular files of bounded size. Anything else is refused
// with a message before a byte is read, because it could never end or never start: /dev/zero as
// --tf grew to 23 GB, a FIFO as --session waited forever for a writer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace lwv::kernel {

/// 64 MiB: a session of a million stroke points is about 20 MB of JSON.
inline constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;

/// The contents of `file`. Throws InputError naming the file when it is missing, not a regular
/// file (a folder, FIFO, device or socket), larger than `limit` bytes, or cannot be read. Never
/// blocks on a FIFO and never reads more than limit + 1 bytes.
std::string readBoundedFile(const std::filesystem::path& file, std::uint64_t limit = kMaxTextFileBytes);

}  // namespace lwv::kernel
