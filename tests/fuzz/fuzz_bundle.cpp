// Fuzzes the bundle reader past its checksums: a custom mutator takes a bundle apart into its
// sections, mutates one payload (or the section list), and writes it back with valid CRCs and
// end record, so that the fuzzer reaches the structural checks and everything after them (the
// simplification walks the branch tree; a crafted cycle in it once grew until the kernel killed
// the process). Any input either reads as a bundle whose relabelling works, or raises InputError;
// nothing else may happen (no other exception, no crash, no hang: libFuzzer's -timeout).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <zlib.h>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace {

struct Section {
  std::string tag, payload;
};

std::uint32_t crcOf(const std::string& s) {
  return static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

template <typename T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// The sections before "END ", or false when `data` is no bundle container.
bool split(const std::uint8_t* data, std::size_t size, std::uint32_t& version, std::vector<Section>& sections) {
  if (size < 16 || std::memcmp(data, "LWVBUNDL", 8) != 0) return false;
  version = load<std::uint32_t>(data + 8);
  for (std::size_t at = 16; at + 16 <= size;) {
    Section s{std::string(reinterpret_cast<const char*>(data + at), 4), {}};
    const auto length = load<std::uint64_t>(data + at + 4);
    at += 16;
    if (length > size - at) return false;
    s.payload.assign(reinterpret_cast<const char*>(data + at), length);
    at += length;
    if (s.tag == "END ") return true;
    sections.push_back(std::move(s));
  }
  return false;
}

std::string join(std::uint32_t version, const std::vector<Section>& sections) {
  std::string out("LWVBUNDL", 8), crcs;
  put(out, version);
  put(out, static_cast<std::uint32_t>(sections.size()));
  auto append = [&](const std::string& tag, const std::string& payload) {
    out += tag;
    put(out, static_cast<std::uint64_t>(payload.size()));
    put(out, crcOf(payload));
    out += payload;
  };
  for (const auto& s : sections) {
    append(s.tag, s.payload);
    put(crcs, crcOf(s.payload));
  }
  std::string end;
  put(end, crcOf(crcs));
  append("END ", end);
  return out;
}

/// A branch record's parent (BRAN: 48 or 64 bytes a record, the parent at byte 8) set to another
/// record's index: the mutation that reaches cycles and self-parents without luck.
void rewireParent(std::string& bran, std::mt19937& rng) {
  const std::size_t record = bran.size() % 64 == 0 && bran.size() >= 64 ? 64 : 48;
  const std::size_t count = bran.size() / record;
  if (count == 0) return;
  const auto child = rng() % count;
  const auto parent = static_cast<std::uint32_t>(rng() % (count + 2));  // sometimes out of range
  std::memcpy(bran.data() + child * record + 8, &parent, 4);
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize, unsigned seed) {
  std::uint32_t version = 0;
  std::vector<Section> sections;
  std::mt19937 rng(seed);
  if (!split(data, size, version, sections) || sections.empty() || rng() % 16 == 0)
    return LLVMFuzzerMutate(data, size, maxSize);  // the container itself, now and then
  Section& s = sections[rng() % sections.size()];
  if (s.tag == "BRAN" && rng() % 2 == 0) {
    rewireParent(s.payload, rng);
  } else if (rng() % 8 == 0) {
    s.payload.resize(rng() % (s.payload.size() + 2));  // a section of the wrong size
  } else {
    std::vector<std::uint8_t> buffer(s.payload.begin(), s.payload.end());
    buffer.resize(buffer.size() + 64);
    buffer.resize(LLVMFuzzerMutate(buffer.data(), s.payload.size(), buffer.size()));
    s.payload.assign(buffer.begin(), buffer.end());
  }
  const std::string out = join(version, sections);
  if (out.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // readBundle reads a file: one per fuzzing process, rewritten for every input.
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("lwv-fuzz-bundle-" + std::to_string(::getpid()) + ".lwv");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    lwv::kernel::Bundle b = lwv::kernel::readBundle(file);
    if (b.labels.size() != b.volume.size() || b.branches.empty()) std::abort();  // what readBundle promises
    auto params = b.params;
    params.branches = 1 + params.branches / 2;
    b.relabel(params);  // the simplification and the labels over the crafted tree
    for (auto l : b.labels)
      if (l >= b.branches.size()) std::abort();
  } catch (const lwv::kernel::InputError&) {
  }
  return 0;
}
