#include "bundle/bundle.hpp"

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "bundle/bundle_checks.hpp"
#include "common/input_error.hpp"
#include "io/checksum.hpp"
#include "common/number_ranges.hpp"
#include "io/atomic_file.hpp"
#include "io/volume_format.hpp"
#include "memory/memory_guard.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

/// Preprocessing's peak above the loaded volume, at least: the sort's order, the segments and the
/// labels (docs/topology-performance.md measures 10–40 B/voxel; noisy volumes take more).
constexpr std::uint64_t kPreprocessBytesPerVoxel = 10;

constexpr char kMagic[8] = {'L', 'W', 'V', 'B', 'U', 'N', 'D', 'L'};

#pragma pack(push, 1)
struct BranchRecordV1 {  // one full-decomposition branch as format version 1 stored it
  std::uint32_t extremum, saddle, parent;
  std::uint8_t kind, pad[3];
  double persistence;
  std::uint64_t voxels;
  double minValue, maxValue;
};
struct BranchRecord {  // version 2: with the plateau depth, the hypervolume and the prominent voxels
  BranchRecordV1 v1;
  double depth, hypervolume;
  std::uint64_t prominent;
};
struct GrownRecord {
  std::uint32_t voxel, from, to;
};
#pragma pack(pop)
static_assert(sizeof(BranchRecordV1) == 48 && sizeof(BranchRecord) == 72 && sizeof(GrownRecord) == 12);

template <typename T>
std::string_view bytesOf(const std::vector<T>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

// ---- writing -----------------------------------------------------------------------------------

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

nlohmann::json metadataOf(const Bundle& b) {
  const auto& v = b.volume;
  return {{"dims", v.dims},
          {"type", lwv::toString(v.type)},
          {"spacing", v.spacing},
          {"range", {v.minValue, v.maxValue}},
          {"nonfinite", v.nonFinite},
          {"orientation",
           {{"origin", v.orientation.origin},
            {"direction", v.orientation.direction},
            {"patient", v.orientation.patient}}},
          {"source", b.source},
          {"params",
           {{"branches", b.params.branches},
            {"persistence", b.params.persistence},
            {"measure", topology::toString(b.params.measure)},
            {"min_blob_depth", b.params.minBlobDepth},
            {"noise_sigmas", b.params.noiseSigmas},
            {"ties", topology::toString(b.ties)}}},
          {"segments", b.decomposition.segmentBranch.size()},
          {"noise_floor", b.decomposition.noiseFloor},
          {"full_branches", b.decomposition.branches.size()},
          {"critical_nodes", b.criticalNodes}};
}

std::vector<BranchRecord> recordsOf(const topology::Decomposition& d) {
  std::vector<BranchRecord> out(d.branches.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& b = d.branches[i];
    out[i] = {{b.extremum, b.saddle, b.parent, static_cast<std::uint8_t>(b.kind), {0, 0, 0}, b.persistence, b.voxels,
               b.minValue, b.maxValue},
              b.depth,
              b.hypervolume,
              b.prominent};
  }
  return out;
}

std::vector<GrownRecord> recordsOf(const std::vector<topology::GrownVoxel>& grown) {
  std::vector<GrownRecord> out(grown.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {grown[i].voxel, grown[i].from, grown[i].to};
  return out;
}

// ---- reading -----------------------------------------------------------------------------------

struct Sections {
  std::uint32_t version = 0;
  std::map<std::string, std::string> payload;
};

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

Sections readSections(const fs::path& file, const std::string& what) {
  Sections s;
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(what, "no such file");
  if (fs::is_directory(file, ec)) refuseNonBundle(file, what);
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec) throw InputError(what, "cannot read: " + ec.message());
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() != 8 || std::memcmp(magic, kMagic, 8) != 0) refuseNonBundle(file, what);
  std::uint32_t count = 0;
  std::uint32_t& version = s.version;
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw InputError(what, "truncated bundle header");
  if (version != kBundleFormatVersion && version != 1)
    throw InputError(what, "bundle format version " + std::to_string(version) + ", this lwv reads version " +
                               std::to_string(kBundleFormatVersion) + " (preprocess the volume again)");
  // Every section is read whole, then copied into its array: twice the file at the peak.
  memory::ensureFits(what, "reading the bundle", 2 * size);
  std::string crcs;
  std::uint64_t offset = 16;
  for (std::uint32_t k = 0;; ++k) {
    char tag[4];
    std::uint64_t length = 0;
    std::uint32_t crc = 0;
    in.read(tag, 4);
    in.read(reinterpret_cast<char*>(&length), 8);
    in.read(reinterpret_cast<char*>(&crc), 4);
    if (!in) throw InputError(what, "truncated: the bundle ends after " + std::to_string(k) + " sections");
    offset += 16;
    const std::string name(tag, 4);
    if (length > size - std::min(offset, size))
      throw InputError(what, "truncated: section '" + name + "' is cut off");
    std::string payload(length, '\0');
    in.read(payload.data(), static_cast<std::streamsize>(length));
    offset += length;
    if (crc32Of(payload.data(), payload.size()) != crc)
      throw InputError(what, "corrupt: checksum mismatch in section '" + name + "'");
    if (name == "END ") {
      std::uint32_t all = 0;
      if (payload.size() == 4) std::memcpy(&all, payload.data(), 4);
      if (k != count || payload.size() != 4 || all != crc32Of(crcs.data(), crcs.size()))
        throw InputError(what, "corrupt: the section list does not match its end record");
      return s;
    }
    put(crcs, crc);
    s.payload[name] = std::move(payload);
  }
}

const std::string& section(const Sections& s, const std::string& tag, const std::string& what) {
  const auto it = s.payload.find(tag);
  if (it == s.payload.end()) throw InputError(what, "corrupt: the bundle lacks section '" + tag + "'");
  return it->second;
}

template <typename T>
std::vector<T> arrayOf(const std::string& payload, std::size_t expected, const std::string& tag, const std::string& what) {
  if (payload.size() != expected * sizeof(T))
    throw InputError(what, "corrupt: section '" + tag + "' has the wrong size");
  std::vector<T> out(expected);
  if (!payload.empty()) std::memcpy(out.data(), payload.data(), payload.size());  // an empty vector's data() may be null
  return out;
}

topology::SimplifyParams paramsOf(const nlohmann::json& j, const std::string& what) {
  topology::SimplifyParams p;
  p.branches = j.at("branches").get<std::uint32_t>();
  p.persistence = j.at("persistence").get<double>();
  const auto measure = j.at("measure").get<std::string>();
  if (!topology::measureNamed(measure, p.measure)) throw InputError(what, "corrupt: unknown measure '" + measure + "'");
  p.minBlobDepth = j.value("min_blob_depth", 0.0);  // version 1: no blobs were separated
  p.noiseSigmas = j.value("noise_sigmas", 0.0);     // version 1: every persistence > 0 counted
  return p;
}

topology::Ties tiesOf(const nlohmann::json& j) {
  return j.value("ties", std::string("index")) == "geometry" ? topology::Ties::Geometry : topology::Ties::Index;
}

// Version 1 stored no hypervolumes: one pass over the voxels gives them.
void fillHypervolumes(Bundle& b) {
  auto& branches = b.decomposition.branches;
  std::vector<double> sum(branches.size(), 0.0);
  const auto view = b.volume.view();
  for (std::size_t v = 0; v < b.voxelSegment.size(); ++v)
    sum[b.decomposition.segmentBranch[b.voxelSegment[v]]] += view.valueAt(v);
  for (std::size_t i = 0; i < branches.size(); ++i) {
    const double above = sum[i] - static_cast<double>(branches[i].voxels) * view.valueAt(branches[i].saddle);
    branches[i].hypervolume = std::max(0.0, branches[i].kind == lwv::BranchKind::Min ? -above : above);
  }
}

void checkConsistent(const Bundle& b, const std::string& what) {
  checkBundleStructure(b, what);  // a tree, values and counts in range: what simplification relies on
  const auto segments = b.decomposition.segmentBranch.size();
  const auto branches = b.decomposition.branches.size();
  if (branches == 0) throw InputError(what, "corrupt: no branches");
  for (auto s : b.voxelSegment)
    if (s >= segments) throw InputError(what, "corrupt: a voxel's segment is out of range");
  for (auto br : b.decomposition.segmentBranch)
    if (br >= branches) throw InputError(what, "corrupt: a segment's branch is out of range");
  for (const auto& br : b.decomposition.branches)
    if (br.parent >= branches || br.extremum >= b.volume.size() || br.saddle >= b.volume.size())
      throw InputError(what, "corrupt: a branch refers out of range");
  for (const auto& g : b.decomposition.grown)
    if (g.voxel >= b.volume.size() || g.from >= branches || g.to >= branches)
      throw InputError(what, "corrupt: a grown voxel refers out of range");
}

}  // namespace

void Bundle::relabel(const topology::SimplifyParams& p) {
  const auto s = topology::simplify(decomposition, p, volume.view());
  labels = topology::labelVoxels(s, decomposition, voxelSegment);
  branches = s.branches;
  measures = s.measures;
  noiseFloor = s.noiseFloor;
  params = p;
}

Bundle makeBundle(Volume volume, std::string source, const topology::SimplifyParams& params,
                  const topology::Progress& progress, topology::StageTimings* timings, topology::Ties ties) {
  memory::ensureFits(source, "preprocessing", kPreprocessBytesPerVoxel * volume.size());
  Bundle b;
  b.volume = std::move(volume);
  b.source = std::move(source);
  b.ties = ties;
  topology::Topology t = topology::computeTopology(b.volume, progress, {ties, params.minBlobDepth, params.noiseSigmas});
  b.voxelSegment = std::move(t.voxelSegment);
  b.decomposition = std::move(t.decomposition);
  b.criticalNodes = t.nodes.size();
  if (progress) progress("labels", 0.97);
  const auto start = std::chrono::steady_clock::now();
  b.relabel(params);
  t.timings.emplace_back("labels", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (timings) *timings = std::move(t.timings);
  return b;
}

void writeBundle(const Bundle& b, const fs::path& file) {
  // Never write what readBundle refuses: a NaN persistence was written as null, and every later
  // command (relabel included) failed on the bundle.
  checkedNumber(b.params.persistence, ranges::kPersistence, file.string());
  OutputFile out(file);
  std::string header(kMagic, 8);
  const std::uint32_t sections = 7 + (b.susan ? 1 : 0);
  put(header, kBundleFormatVersion);
  put(header, sections);
  out.write(header);
  std::string crcs;
  auto writeSection = [&](const char* tag, std::string_view payload) {
    std::string head(tag, 4);
    const std::uint32_t crc = crc32Of(payload.data(), payload.size());
    put(head, static_cast<std::uint64_t>(payload.size()));
    put(head, crc);
    out.write(head);
    out.write(payload);
    put(crcs, crc);
  };
  writeSection("META", metadataOf(b).dump());
  writeSection("VOXL", bytesOf(b.volume.bytes));
  writeSection("SEGM", bytesOf(b.voxelSegment));
  writeSection("SEGB", bytesOf(b.decomposition.segmentBranch));
  writeSection("BRAN", bytesOf(recordsOf(b.decomposition)));
  writeSection("LABL", bytesOf(b.labels));
  writeSection("GROW", bytesOf(recordsOf(b.decomposition.grown)));
  if (b.susan) {
    std::string susan;
    for (double v : {b.susan->params.radius, b.susan->params.threshold, b.susan->params.k, b.susan->maxResponse}) put(susan, v);
    susan.append(bytesOf(b.susan->response));
    writeSection("SUSN", susan);
  }
  std::string end;
  put(end, crc32Of(crcs.data(), crcs.size()));
  writeSection("END ", end);
  out.commit();
}

Bundle readBundle(const fs::path& file) {
  const std::string what = file.string();
  const Sections s = readSections(file, what);
  Bundle b;
  try {
    const auto meta = nlohmann::json::parse(section(s, "META", what));
    b.volume.dims = meta.at("dims").get<lwv::Dims>();
    const auto type = meta.at("type").get<std::string>();
    const lwv::ScalarType types[] = {lwv::ScalarType::UInt8, lwv::ScalarType::UInt16, lwv::ScalarType::Int16,
                                     lwv::ScalarType::Float32};
    bool known = false;
    for (auto t : types)
      if (type == lwv::toString(t)) b.volume.type = t, known = true;
    if (!known) throw InputError(what, "corrupt: unknown voxel type '" + type + "'");
    b.volume.spacing = meta.at("spacing").get<std::array<double, 3>>();
    b.source = meta.at("source").get<std::string>();
    b.params = paramsOf(meta.at("params"), what);
    b.ties = tiesOf(meta.at("params"));
    b.criticalNodes = meta.at("critical_nodes").get<std::uint64_t>();
    b.volume.nonFinite = meta.at("nonfinite").get<std::uint64_t>();
    if (meta.contains("orientation")) {  // since issue 25; older bundles: the grid's own axes
      const auto& o = meta.at("orientation");
      b.volume.orientation.origin = o.at("origin").get<std::array<double, 3>>();
      b.volume.orientation.direction = o.at("direction").get<std::array<double, 9>>();
      b.volume.orientation.patient = o.at("patient").get<bool>();
    }
    b.decomposition.noiseFloor = meta.value("noise_floor", 0.0);  // version 1: none
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what, std::string("corrupt metadata: ") + e.what());
  }
  const std::uint64_t n = checkedVoxelCount(b.volume.dims, what);
  b.volume.bytes = arrayOf<std::byte>(section(s, "VOXL", what), n * lwv::bytesPerVoxel(b.volume.type), "VOXL", what);
  const std::uint64_t nonFinite = b.volume.nonFinite;  // of the original file; the stored voxels are finite
  finalizeVolume(b.volume, NonFinitePolicy::Reject, what);
  b.volume.nonFinite = nonFinite;
  b.voxelSegment = arrayOf<std::uint32_t>(section(s, "SEGM", what), n, "SEGM", what);
  const std::string& segb = section(s, "SEGB", what);
  b.decomposition.segmentBranch = arrayOf<std::uint32_t>(segb, segb.size() / 4, "SEGB", what);
  const std::string& bran = section(s, "BRAN", what);
  const auto addBranch = [&](const BranchRecordV1& r, double depth, double hypervolume, std::uint64_t prominent) {
    if (r.kind > 2) throw InputError(what, "corrupt: unknown branch kind");
    topology::FullBranch f;
    f.extremum = r.extremum;
    f.saddle = r.saddle;
    f.kind = static_cast<lwv::BranchKind>(r.kind);
    f.parent = r.parent;
    f.persistence = r.persistence;
    f.depth = depth;
    f.voxels = r.voxels;
    f.minValue = r.minValue;
    f.maxValue = r.maxValue;
    f.hypervolume = hypervolume;
    f.prominent = prominent;
    b.decomposition.branches.push_back(f);
  };
  if (s.version == 1) {
    for (const auto& r : arrayOf<BranchRecordV1>(bran, bran.size() / sizeof(BranchRecordV1), "BRAN", what)) addBranch(r, 0.0, 0.0, r.voxels);
  } else {
    for (const auto& r : arrayOf<BranchRecord>(bran, bran.size() / sizeof(BranchRecord), "BRAN", what))
      addBranch(r.v1, r.depth, r.hypervolume, r.prominent);
    const std::string& grow = section(s, "GROW", what);
    for (const auto& g : arrayOf<GrownRecord>(grow, grow.size() / sizeof(GrownRecord), "GROW", what))
      b.decomposition.grown.push_back({g.voxel, g.from, g.to});
  }
  checkConsistent(b, what);
  if (s.version == 1) fillHypervolumes(b);
  auto simplified = topology::simplify(b.decomposition, b.params, b.volume.view());
  b.branches = std::move(simplified.branches);
  b.measures = std::move(simplified.measures);
  b.noiseFloor = simplified.noiseFloor;
  b.labels = arrayOf<lwv::BranchId>(section(s, "LABL", what), n, "LABL", what);
  for (auto l : b.labels)
    if (l >= b.branches.size()) throw InputError(what, "corrupt: a label is out of range");
  if (const auto it = s.payload.find("SUSN"); it != s.payload.end()) {
    const std::string& p = it->second;
    if (p.size() != 4 * sizeof(double) + n) throw InputError(what, "corrupt: section 'SUSN' has the wrong size");
    SusanField f;
    double header[4];
    std::memcpy(header, p.data(), sizeof header);
    f.params = {header[0], header[1], header[2]};
    f.maxResponse = header[3];
    f.response.assign(reinterpret_cast<const std::uint8_t*>(p.data()) + sizeof header,
                      reinterpret_cast<const std::uint8_t*>(p.data()) + p.size());
    b.susan = std::move(f);
  }
  return b;
}

}  // namespace lwv::kernel
