#include "bundle/bundle_sections.hpp"

#include <cstring>
#include <fstream>

#include "bundle/bricked_array.hpp"
#include "core/common/input_error.hpp"
#include "core/io/checksum.hpp"
#include "core/io/volume_format.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'L', 'W', 'V', 'B', 'U', 'N', 'D', 'L'};
constexpr std::uint32_t kOldestVersion = 1, kNewestVersion = 3;

/// A volume given where a bundle belongs is the usual mistake (lwv render scan.nii): the refusal
/// names what the file is, by its name or its kind as lwv info would read it, and the way on.
[[noreturn]] void refuseNonBundle(const fs::path& file, const std::string& what) {
  std::string kind;
  try {
    switch (detectVolumeFormat(file, what)) {
      case VolumeFormat::Dicom: kind = fs::is_directory(file) ? "a DICOM folder" : "a DICOM file"; break;
      case VolumeFormat::Nrrd: kind = "an NRRD volume"; break;
      case VolumeFormat::Nifti: kind = "a NIfTI volume"; break;
      case VolumeFormat::MetaImage: kind = "a MetaImage volume"; break;
      case VolumeFormat::Vti: kind = "a VTK image data volume"; break;
      case VolumeFormat::Raw: {
        const std::string name = file.filename().string();
        if (name.ends_with(".raw") || name.ends_with(".raw.gz")) kind = "a raw volume";
        break;
      }
    }
  } catch (const InputError&) {
    // A format lwv does not read: nothing more to say than that it is no bundle.
  }
  if (kind.empty()) throw InputError(what, "not an lwv bundle");
  throw InputError(what, kind + ", not an lwv bundle (make one with lwv preprocess)");
}

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace

BundleSections::BundleSections(fs::path file, std::string what) : file_(std::move(file)), what_(std::move(what)) {
  std::error_code ec;
  if (!fs::exists(file_, ec)) throw InputError(what_, "no such file");
  if (fs::is_directory(file_, ec)) refuseNonBundle(file_, what_);
  const std::uint64_t size = fs::file_size(file_, ec);
  if (ec) throw InputError(what_, "cannot read: " + ec.message());
  fileSize_ = size;
  std::ifstream in(file_, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() != 8 || std::memcmp(magic, kMagic, 8) != 0) refuseNonBundle(file_, what_);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&version_), 4);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw InputError(what_, "truncated bundle header");
  if (version_ < kOldestVersion || version_ > kNewestVersion)
    throw InputError(what_, "bundle format version " + std::to_string(version_) + ", this lwv reads versions " +
                                std::to_string(kOldestVersion) + " to " + std::to_string(kNewestVersion) +
                                " (preprocess the volume again)");
  std::string crcs;
  std::uint64_t offset = 16;
  for (std::uint32_t k = 0;; ++k) {
    char tag[4];
    Entry e;
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(tag, 4);
    in.read(reinterpret_cast<char*>(&e.size), 8);
    in.read(reinterpret_cast<char*>(&e.crc), 4);
    if (!in) throw InputError(what_, "truncated: the bundle ends after " + std::to_string(k) + " sections");
    offset += 16;
    const std::string name(tag, 4);
    if (e.size > size - std::min(offset, size)) throw InputError(what_, "truncated: section '" + name + "' is cut off");
    e.offset = offset;
    offset += e.size;
    if (name == "END ") {
      std::uint32_t all = 0;
      if (e.size == 4) {
        readAt(e, &all);
        if (crc32Of(&all, 4) != e.crc) throw InputError(what_, "corrupt: checksum mismatch in section 'END '");
      }
      if (k != count || e.size != 4 || all != crc32Of(crcs.data(), crcs.size()))
        throw InputError(what_, "corrupt: the section list does not match its end record");
      return;
    }
    put(crcs, e.crc);
    index_[name] = e;
  }
}

const BundleSections::Entry& BundleSections::entry(const std::string& tag) const {
  const auto it = index_.find(tag);
  if (it == index_.end()) throw InputError(what_, "corrupt: the bundle lacks section '" + tag + "'");
  return it->second;
}

void BundleSections::readAt(const Entry& e, void* out) const {
  std::ifstream in(file_, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(e.offset));
  in.read(static_cast<char*>(out), static_cast<std::streamsize>(e.size));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != e.size) throw InputError(what_, "truncated: a section is cut off");
}

std::string BundleSections::payload(const std::string& tag, Check check) const {
  const Entry& e = entry(tag);
  std::string bytes(e.size, '\0');
  if (e.size > 0) readAt(e, bytes.data());
  const std::uint32_t crc = check == Check::Whole ? crc32Of(bytes.data(), bytes.size()) : bricks::tableCrc(bytes);
  if (crc != e.crc) throw InputError(what_, "corrupt: checksum mismatch in section '" + tag + "'");
  return bytes;
}

std::string_view BundleSections::mapped(const std::string& tag, Check check) const {
  const Entry& e = entry(tag);
  if (!mapping_) mapping_ = std::make_unique<MappedFile>(file_, fileSize_, what_);
  const std::string_view bytes = mapping_->bytes(e.offset, e.size);  // within the file: the index checked it
  const std::uint32_t crc = check == Check::Whole ? crc32Of(bytes.data(), bytes.size()) : bricks::tableCrc(bytes);
  if (crc != e.crc) throw InputError(what_, "corrupt: checksum mismatch in section '" + tag + "'");
  return bytes;
}

void BundleSections::readInto(const std::string& tag, void* out, std::uint64_t bytes) const {
  const Entry& e = entry(tag);
  if (e.size != bytes) throw InputError(what_, "corrupt: section '" + tag + "' has the wrong size");
  if (e.size > 0) readAt(e, out);
  if (crc32Of(out, bytes) != e.crc) throw InputError(what_, "corrupt: checksum mismatch in section '" + tag + "'");
}

SectionWriter::SectionWriter(const fs::path& file, std::uint32_t version, std::uint32_t sections)
    : out_(file), file_(file), announced_(sections) {
  std::string header(kMagic, 8);
  put(header, version);
  put(header, sections);  // before the END record
  out_.write(header);
}

void SectionWriter::add(const char* tag, std::string_view payload) { add(tag, payload, crc32Of(payload.data(), payload.size())); }

void SectionWriter::add(const char* tag, std::string_view payload, std::uint32_t crc) {
  if (added_ == announced_ && std::string_view(tag, 4) != "END ")
    throw InputError(file_.string(), "internal: more sections written than the " + std::to_string(announced_) + " announced");
  std::string head(tag, 4);
  put(head, static_cast<std::uint64_t>(payload.size()));
  put(head, crc);
  out_.write(head);
  out_.write(payload);
  put(crcs_, crc);
  ++added_;
}

void SectionWriter::commit() {
  if (added_ != announced_)
    throw InputError(file_.string(), "internal: " + std::to_string(added_) + " sections written, " + std::to_string(announced_) +
                                         " announced");
  std::string end;
  put(end, crc32Of(crcs_.data(), crcs_.size()));
  add("END ", end);  // (its CRC joins crcs_ after use: nothing reads them again)
  out_.commit();
}

}  // namespace lwv::kernel
