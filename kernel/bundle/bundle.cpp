#include "bundle/bundle.hpp"

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "bundle/bricked_array.hpp"
#include "bundle/assembled_bundle.hpp"
#include "bundle/bundle_checks.hpp"
#include "bundle/bundle_parts.hpp"
#include "bundle/bundle_sections.hpp"
#include "core/common/input_error.hpp"
#include "core/common/number_ranges.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

/// Preprocessing's peak above the loaded volume, at least: the sort's order, the segments and the
/// labels (docs/topology-performance.md measures 10–40 B/voxel; noisy volumes take more).
constexpr std::uint64_t kPreprocessBytesPerVoxel = 10;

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

/// The per-voxel sections: by bricks compressed from format 3, decoded from the mapped file; raw before.
template <typename T>
void readPerVoxel(const BundleSections& s, const std::string& tag, const lwv::Dims& dims, T* out, const std::string& what) {
  const std::uint64_t n = lwv::voxelCount(dims);
  if (s.version() < 3) return s.readInto(tag, out, n * sizeof(T));
  bricks::decode(s.mapped(tag, BundleSections::Check::BrickTable), out, sizeof(T), dims, tag, what);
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

// A list section's bytes: compressed in runs from format 3 (at most one element per voxel).
std::string listOf(const BundleSections& s, const std::string& tag, std::size_t elementSize, std::uint64_t voxels,
                   const std::string& what) {
  if (s.version() < 3) return s.payload(tag);
  return bricks::decodeList(s.mapped(tag), elementSize, std::max<std::uint64_t>(voxels, 1), tag, what);
}

}  // namespace

namespace bundle_parts {

std::uint64_t listsNeed(const BundleSections& s) {
  // Each list is held twice while read (its decoded bytes, then its records); format 3's lists
  // give their count first, earlier formats' their raw size.
  const auto decoded = [&](const char* tag, std::uint64_t elementSize) -> std::uint64_t {
    if (!s.has(tag)) return 0;
    if (s.version() < 3) return s.sizeOf(tag);
    const std::string_view payload = s.mapped(tag);
    std::uint64_t count = 0;
    if (payload.size() >= sizeof count) std::memcpy(&count, payload.data(), sizeof count);
    return std::min<std::uint64_t>(count, std::uint64_t{1} << 40) * elementSize;
  };
  const std::uint64_t lists = decoded("SEGB", 4) + decoded("BRAN", sizeof(BranchRecord)) + decoded("GROW", sizeof(GrownRecord));
  const std::uint64_t susan = s.has("SUSN") ? s.sizeOf("SUSN") : 0;
  return 2 * (lists + susan);
}

}  // namespace bundle_parts

namespace {

// What reading holds at its peak: the arrays, the lists and the SUSAN field. Format 3's compressed
// bricks are decoded from the file mapped into memory, whose pages are the page cache's, not the
// process's; the raw sections of earlier formats are read straight into their arrays.
std::uint64_t readingNeed(const BundleSections& s, std::uint64_t voxels, std::size_t bytesPerVoxel) {
  return voxels * (bytesPerVoxel + sizeof(std::uint32_t) + sizeof(lwv::BranchId)) + bundle_parts::listsNeed(s);
}

void readVoxels(const BundleSections& s, Volume& v, const std::string& what) {
  switch (lwv::bytesPerVoxel(v.type)) {
    case 1: return readPerVoxel(s, "VOXL", v.dims, reinterpret_cast<std::uint8_t*>(v.bytes.data()), what);
    case 2: return readPerVoxel(s, "VOXL", v.dims, reinterpret_cast<std::uint16_t*>(v.bytes.data()), what);
    default: return readPerVoxel(s, "VOXL", v.dims, reinterpret_cast<std::uint32_t*>(v.bytes.data()), what);
  }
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

void writeBundle(const Bundle& b, const fs::path& file, const BundleWriteOptions& options) {
  // Never write what readBundle refuses: a NaN persistence was written as null, and every later
  // command (relabel included) failed on the bundle.
  checkedNumber(b.params.persistence, ranges::kPersistence, file.string());
  if (options.version != 2 && options.version != 3)
    throw std::invalid_argument("writeBundle: format version " + std::to_string(options.version) + " is not written");
  SectionWriter out(file, options.version, 7 + (b.susan ? 1 : 0));
  auto writeWhole = [&](const char* tag, std::string_view payload) { out.add(tag, payload); };
  // Format 3: the per-voxel arrays by bricks, compressed on every core (bricked_array.hpp).
  auto writePerVoxel = [&](const char* tag, const void* data, std::size_t elementSize, std::size_t count) {
    if (options.version < 3) return writeWhole(tag, {static_cast<const char*>(data), count * elementSize});
    const std::string payload = bricks::encode(data, elementSize, b.volume.dims, {options.level, options.threads});
    out.add(tag, payload, bricks::tableCrc(payload));
  };
  // And the lists that grow with the voxels (segments, branches, grown voxels), in runs.
  auto writeList = [&](const char* tag, const auto& list) {
    if (options.version < 3) return writeWhole(tag, bytesOf(list));
    writeWhole(tag, bricks::encodeList(list.data(), sizeof(list[0]), list.size(), {options.level, options.threads}));
  };
  writeWhole("META", metadataOf(b).dump());
  writePerVoxel("VOXL", b.volume.bytes.data(), lwv::bytesPerVoxel(b.volume.type), b.volume.size());
  writePerVoxel("SEGM", b.voxelSegment.data(), sizeof(std::uint32_t), b.voxelSegment.size());
  writeList("SEGB", b.decomposition.segmentBranch);
  writeList("BRAN", recordsOf(b.decomposition));
  writePerVoxel("LABL", b.labels.data(), sizeof(lwv::BranchId), b.labels.size());
  writeList("GROW", recordsOf(b.decomposition.grown));
  if (b.susan) writeWhole("SUSN", bundle_parts::susanPayload(*b.susan));
  out.commit();
}

namespace bundle_parts {

Bundle headOf(const BundleSections& s, const std::string& what) {
  Bundle b;
  try {
    const auto meta = nlohmann::json::parse(s.payload("META"));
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
  return b;
}

void finalizeVoxels(Bundle& b, const std::string& what) {
  const std::uint64_t nonFinite = b.volume.nonFinite;  // of the original file; the stored voxels are finite
  finalizeVolume(b.volume, NonFinitePolicy::Reject, what);
  b.volume.nonFinite = nonFinite;
}

void readLists(const BundleSections& s, Bundle& b, const std::string& what) {
  const std::uint64_t n = b.volume.size();
  const std::string segb = listOf(s, "SEGB", 4, n, what);
  b.decomposition.segmentBranch = arrayOf<std::uint32_t>(segb, segb.size() / 4, "SEGB", what);
  const std::string bran = listOf(s, "BRAN", s.version() == 1 ? sizeof(BranchRecordV1) : sizeof(BranchRecord), n, what);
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
  if (s.version() == 1) {
    for (const auto& r : arrayOf<BranchRecordV1>(bran, bran.size() / sizeof(BranchRecordV1), "BRAN", what)) addBranch(r, 0.0, 0.0, r.voxels);
  } else {
    for (const auto& r : arrayOf<BranchRecord>(bran, bran.size() / sizeof(BranchRecord), "BRAN", what))
      addBranch(r.v1, r.depth, r.hypervolume, r.prominent);
    const std::string grow = listOf(s, "GROW", sizeof(GrownRecord), n, what);
    for (const auto& g : arrayOf<GrownRecord>(grow, grow.size() / sizeof(GrownRecord), "GROW", what))
      b.decomposition.grown.push_back({g.voxel, g.from, g.to});
  }
  checkConsistent(b, what);
  if (s.version() == 1) fillHypervolumes(b);
  auto simplified = topology::simplify(b.decomposition, b.params, b.volume.view());
  b.branches = std::move(simplified.branches);
  b.measures = std::move(simplified.measures);
  b.noiseFloor = simplified.noiseFloor;
}

void checkLabels(const Bundle& b, const std::string& what) {
  for (auto l : b.labels)
    if (l >= b.branches.size()) throw InputError(what, "corrupt: a label is out of range");
}

void readSusan(const BundleSections& s, Bundle& b, const std::string& what) {
  if (!s.has("SUSN")) return;
  const std::string p = s.payload("SUSN");
  if (p.size() != 4 * sizeof(double) + b.volume.size()) throw InputError(what, "corrupt: section 'SUSN' has the wrong size");
  SusanField f;
  double header[4];
  std::memcpy(header, p.data(), sizeof header);
  f.params = {header[0], header[1], header[2]};
  f.maxResponse = header[3];
  f.response.assign(reinterpret_cast<const std::uint8_t*>(p.data()) + sizeof header,
                    reinterpret_cast<const std::uint8_t*>(p.data()) + p.size());
  b.susan = std::move(f);
}

std::string metadataPayload(const Bundle& b) { return metadataOf(b).dump(); }

std::string listPayload(const Bundle& b, const char* tag, int level, unsigned threads) {
  const auto encode = [&](const auto& list) {
    return bricks::encodeList(list.data(), sizeof(list[0]), list.size(), {level, threads});
  };
  const std::string t(tag);
  if (t == "SEGB") return encode(b.decomposition.segmentBranch);
  if (t == "BRAN") return encode(recordsOf(b.decomposition));
  if (t == "GROW") return encode(recordsOf(b.decomposition.grown));
  throw std::invalid_argument("listPayload: no list '" + t + "'");
}

std::string susanPayload(const SusanField& susan) {
  std::string out;
  for (double v : {susan.params.radius, susan.params.threshold, susan.params.k, susan.maxResponse}) put(out, v);
  out.append(bytesOf(susan.response));
  return out;
}

}  // namespace bundle_parts

Bundle readBundle(const fs::path& file) {
  if (isAssembledBundle(file)) return readAssembledBundle(file);
  const std::string what = file.string();
  const BundleSections s(file, what);
  Bundle b = bundle_parts::headOf(s, what);
  const std::uint64_t n = checkedVoxelCount(b.volume.dims, what);
  memory::ensureFits(what, "reading the bundle", readingNeed(s, n, lwv::bytesPerVoxel(b.volume.type)));
  b.volume.bytes.resize(n * lwv::bytesPerVoxel(b.volume.type));
  readVoxels(s, b.volume, what);
  bundle_parts::finalizeVoxels(b, what);
  b.voxelSegment.resize(n);
  readPerVoxel(s, "SEGM", b.volume.dims, b.voxelSegment.data(), what);
  bundle_parts::readLists(s, b, what);
  b.labels.resize(n);
  readPerVoxel(s, "LABL", b.volume.dims, b.labels.data(), what);
  bundle_parts::checkLabels(b, what);
  bundle_parts::readSusan(s, b, what);
  return b;
}

}  // namespace lwv::kernel
