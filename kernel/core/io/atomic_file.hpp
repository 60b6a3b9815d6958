// Every file lwv writes goes through OutputFile, so that an output path is followed, never
// replaced by something else:
//   - a regular file (or a new name) is written to NAME.tmp-PID in the same folder and renamed
//     over the target on commit, so a crash or a full disk leaves the old file or the new one,
//     never half of one; the temporary is removed when the write fails;
//   - a symbolic link is followed: the file it points at is replaced (atomically, beside it), and
//     the link stays a link;
//   - a character device or a FIFO (/dev/null, /dev/stdout, a pipe) is written in place; a FIFO
//     nobody reads is refused instead of waiting for a reader;
//   - anything else (a folder, a block device, a socket) is refused with the reason.
// Temporaries of processes that no longer run (killed mid-write) are removed when their target
// is next written.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lwv::kernel {

class OutputFile {
 public:
  /// Opens the output (see above). Throws InputError naming `target` when it cannot be written.
  explicit OutputFile(const std::filesystem::path& target);
  /// Without commit(): the temporary is removed and the target left as it was.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes and, for a regular file, renames the temporary over the target. Throws InputError.
  void commit();

  /// Whether the output is replaced by rename (false: written in place, a device or a FIFO).
  bool atomic() const { return !temp_.empty(); }

 private:
  [[noreturn]] void fail(const std::string& doing);
  std::filesystem::path target_;  ///< as the user named it (for messages)
  std::filesystem::path final_;   ///< the file a rename replaces (links followed)
  std::filesystem::path temp_;    ///< empty when written in place
  int fd_ = -1;
  bool committed_ = false;
};

/// The whole of `bytes` as the file `target`, through an OutputFile.
void writeOutputFile(const std::filesystem::path& target, std::string_view bytes);

/// Several outputs of one command, each staged in its OutputFile and committed only when all of
/// them were written: a failure writing one (a full disk, a bad path) leaves every target as it
/// was, so no command reports failure after writing some of its outputs.
class OutputBatch {
 public:
  /// Opens and writes the output now (a bad path fails before anything is committed).
  void add(const std::filesystem::path& target, std::string_view bytes);
  void commit();

 private:
  struct Staged {
    std::filesystem::path target;
    std::unique_ptr<OutputFile> file;
  };
  std::vector<Staged> staged_;
};

/// Refuses (InputError naming `output`, exit 1) an output that is the same file (device and inode,
/// links followed) as one of `inputs`: writing it would destroy what the command was given.
/// Inputs that do not exist or are empty paths are skipped.
void refuseOutputOverInput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

/// Removes TARGET.tmp-PID files beside `target` whose process PID no longer runs. Returns how many.
int removeStaleTemporaries(const std::filesystem::path& target);

}  // namespace lwv::kernel
