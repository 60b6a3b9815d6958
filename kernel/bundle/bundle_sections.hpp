// The bundle's container (bundle.hpp describes the layout): the header and the index of its
// sections, read first without their payloads, and each payload read on demand and checked by
// its CRC-32 — so that a reader holds one section's bytes at a time, or reads a per-voxel array
// straight into its place, instead of the whole file twice (issue 28).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/io/atomic_file.hpp"
#include "core/io/mapped_file.hpp"

namespace lwv::kernel {

class BundleSections {
 public:
  /// Reads the header and the index; throws InputError naming the file for no such file, a
  /// file that is no bundle (named by what it is, where lwv reads it as a volume), a format
  /// version this lwv does not read, a truncated file, an index that does not match its end record.
  BundleSections(std::filesystem::path file, std::string what);

  std::uint32_t version() const { return version_; }
  bool has(const std::string& tag) const { return index_.count(tag) != 0; }
  /// The payload's size in the file; throws where the section is missing.
  std::uint64_t sizeOf(const std::string& tag) const { return entry(tag).size; }

  /// How a payload's header CRC is computed: of the whole payload, or (bundle format 3's
  /// per-voxel sections, bricked_array.hpp) of its brick table, the bricks checking themselves.
  enum class Check { Whole, BrickTable };
  std::string payload(const std::string& tag, Check check = Check::Whole) const;
  /// The payload in place, in the file mapped into memory (io/mapped_file.hpp), checked as
  /// payload() checks it; valid while this object lives. For the big per-voxel sections, whose
  /// bricks are decoded from it: no copy of the compressed bytes is held.
  std::string_view mapped(const std::string& tag, Check check = Check::Whole) const;
  /// A payload of exactly `bytes` (else "has the wrong size") read straight into `out`, checked.
  void readInto(const std::string& tag, void* out, std::uint64_t bytes) const;

 private:
  struct Entry {
    std::uint64_t offset = 0, size = 0;
    std::uint32_t crc = 0;
  };
  const Entry& entry(const std::string& tag) const;
  void readAt(const Entry& e, void* out) const;

  std::filesystem::path file_;
  std::string what_;
  std::uint64_t fileSize_ = 0;
  mutable std::unique_ptr<MappedFile> mapping_;  // made at the first mapped()
  std::uint32_t version_ = 0;
  std::map<std::string, Entry> index_;
};

/// Writes the container BundleSections reads: the header, then each section as added, then the
/// END record, through OutputFile (a temporary renamed over the target at commit(); without it
/// the target is left as it was). `sections` is the count of add() calls to come, END excluded.
class SectionWriter {
 public:
  SectionWriter(const std::filesystem::path& file, std::uint32_t version, std::uint32_t sections);
  /// A section whose header CRC is the payload's own.
  void add(const char* tag, std::string_view payload);
  /// A section whose header CRC is given (bundle format 3's bricked sections: their brick table's).
  void add(const char* tag, std::string_view payload, std::uint32_t crc);
  /// Writes the END record and renames the temporary; throws InputError where the count of
  /// sections added is not the one announced.
  void commit();

 private:
  OutputFile out_;
  std::filesystem::path file_;
  std::uint32_t announced_ = 0, added_ = 0;
  std::string crcs_;  // every section's CRC, for the END record
};

}  // namespace lwv::kernel
