#include "bundle/assembled_bundle.hpp"

#include <unistd.h>

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bundle/bundle_parts.hpp"
#include "bundle/bundle_sections.hpp"
#include "core/common/input_error.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = "assembly.json";
constexpr const char* kFormatName = "lwv assembled bundle";
constexpr std::uint32_t kManifestVersion = 1, kContainerVersion = 3;
constexpr const char* kTreeFile = "tree.lwvt";
constexpr std::uint32_t kSmallestBrick = 8, kLargestBrick = 1024;

/// The grid of bricks and one brick's block of voxels.
struct BrickGrid {
  lwv::Dims dims{0, 0, 0};
  std::uint32_t edge = 64;
  std::array<std::uint32_t, 3> count{0, 0, 0};

  BrickGrid(const lwv::Dims& d, std::uint32_t e) : dims(d), edge(e) {
    for (int a = 0; a < 3; ++a) count[a] = (d[a] + e - 1) / e;
  }
  std::array<std::uint32_t, 3> origin(const std::array<std::uint32_t, 3>& brick) const {
    return {brick[0] * edge, brick[1] * edge, brick[2] * edge};
  }
  std::array<std::uint32_t, 3> size(const std::array<std::uint32_t, 3>& brick) const {
    std::array<std::uint32_t, 3> s{};
    for (int a = 0; a < 3; ++a) s[a] = std::min(edge, dims[a] - brick[a] * edge);
    return s;
  }
  template <typename F>
  void forEach(F&& f) const {
    for (std::uint32_t z = 0; z < count[2]; ++z)
      for (std::uint32_t y = 0; y < count[1]; ++y)
        for (std::uint32_t x = 0; x < count[0]; ++x) f(std::array<std::uint32_t, 3>{x, y, z});
  }
  static fs::path fileOf(const std::array<std::uint32_t, 3>& b) {
    return fs::path("bricks") / (std::to_string(b[0]) + "_" + std::to_string(b[1]) + "_" + std::to_string(b[2]) + ".lwvk");
  }
};

/// Copies a block between the whole grid's array and the block's own (x fastest in both).
/// `toBlock`: gather from the grid; else scatter into it.
void copyBlock(const BrickGrid& g, const std::array<std::uint32_t, 3>& brick, std::size_t elementSize, const void* from,
               void* to, bool toBlock) {
  const auto o = g.origin(brick), s = g.size(brick);
  const std::size_t row = std::size_t{s[0]} * elementSize;
  for (std::uint32_t z = 0; z < s[2]; ++z)
    for (std::uint32_t y = 0; y < s[1]; ++y) {
      const std::size_t grid = (o[0] + std::size_t{g.dims[0]} * ((o[1] + y) + std::size_t{g.dims[1]} * (o[2] + z))) * elementSize;
      const std::size_t block = (std::size_t{s[0]} * (y + std::size_t{s[1]} * z)) * elementSize;
      if (toBlock) {
        std::memcpy(static_cast<char*>(to) + block, static_cast<const char*>(from) + grid, row);
      } else {
        std::memcpy(static_cast<char*>(to) + grid, static_cast<const char*>(from) + block, row);
      }
    }
}

// ---- writing -----------------------------------------------------------------------------------

void writeTree(const Bundle& b, const fs::path& file) {
  SectionWriter out(file, kContainerVersion, 4 + (b.susan ? 1 : 0));
  out.add("META", bundle_parts::metadataPayload(b));
  for (const char* tag : {"SEGB", "BRAN", "GROW"}) out.add(tag, bundle_parts::listPayload(b, tag, 1, 0));
  if (b.susan) out.add("SUSN", bundle_parts::susanPayload(*b.susan));
  out.commit();
}

void writeBrick(const Bundle& b, const BrickGrid& g, const std::array<std::uint32_t, 3>& brick, const fs::path& file) {
  const auto s = g.size(brick);
  const std::size_t voxels = std::size_t{s[0]} * s[1] * s[2];
  SectionWriter out(file, kContainerVersion, 4);
  out.add("BRIK", nlohmann::json{{"origin", g.origin(brick)}, {"size", s}}.dump());
  std::string block;
  const auto add = [&](const char* tag, const void* whole, std::size_t elementSize) {
    block.resize(voxels * elementSize);
    copyBlock(g, brick, elementSize, whole, block.data(), true);
    out.add(tag, block);
  };
  add("VOXL", b.volume.bytes.data(), lwv::bytesPerVoxel(b.volume.type));
  add("SEGM", b.voxelSegment.data(), sizeof(std::uint32_t));
  add("LABL", b.labels.data(), sizeof(lwv::BranchId));
  out.commit();
}

/// A folder beside `folder` that nothing else names: where the bricks are written before the rename.
fs::path stagingBeside(const fs::path& folder) {
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  std::string name = ".";  // (appended, not summed: GCC 12 warns falsely on the sum)
  name += folder.filename().string();
  name += ".partial-";
  name += std::to_string(getpid());
  return parent / name;
}

// ---- reading -----------------------------------------------------------------------------------

struct Manifest {
  std::uint32_t edge = 0;
  std::array<std::uint32_t, 3> bricks{0, 0, 0};
  fs::path tree;
};

Manifest manifestOf(const fs::path& folder) {
  const fs::path file = folder / kManifest;
  const std::string what = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(what, "cannot read");
  Manifest m;
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.at("format").get<std::string>() != kFormatName) throw InputError(what, std::string("not an ") + kFormatName);
    const auto version = j.at("version").get<std::uint32_t>();
    if (version != kManifestVersion)
      throw InputError(what, "assembled bundle version " + std::to_string(version) + ", this lwv reads version 1");
    m.edge = j.at("brick").get<std::uint32_t>();
    m.bricks = j.at("bricks").get<std::array<std::uint32_t, 3>>();
    const std::string tree = j.at("tree").get<std::string>();
    if (tree.empty() || fs::path(tree).has_parent_path() || tree == "." || tree == "..")
      throw InputError(what, "the tree must be a file in the folder, not '" + tree + "'");
    m.tree = folder / tree;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what, std::string("corrupt: ") + e.what());
  }
  if (m.edge < kSmallestBrick || m.edge > kLargestBrick)
    throw InputError(what, "a brick edge of " + std::to_string(m.edge) + ", not 8 to 1024");
  return m;
}

/// One brick's arrays into the whole grid's, checked to be the block the grid expects there.
void readBrick(Bundle& b, const BrickGrid& g, const std::array<std::uint32_t, 3>& brick, const fs::path& folder,
               std::uint64_t segments, std::string& block) {
  const fs::path file = folder / BrickGrid::fileOf(brick);
  const std::string what = file.string();
  const BundleSections s(file, what);
  const auto o = g.origin(brick), size = g.size(brick);
  try {
    const auto j = nlohmann::json::parse(s.payload("BRIK"));
    if (j.at("origin").get<std::array<std::uint32_t, 3>>() != o || j.at("size").get<std::array<std::uint32_t, 3>>() != size)
      throw InputError(what, "holds another block than the grid's brick " + std::to_string(brick[0]) + "," +
                                 std::to_string(brick[1]) + "," + std::to_string(brick[2]));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what, std::string("corrupt: ") + e.what());
  }
  const std::size_t voxels = std::size_t{size[0]} * size[1] * size[2];
  const auto take = [&](const char* tag, void* whole, std::size_t elementSize) {
    block.resize(voxels * elementSize);
    s.readInto(tag, block.data(), block.size());
    copyBlock(g, brick, elementSize, block.data(), whole, false);
  };
  take("VOXL", b.volume.bytes.data(), lwv::bytesPerVoxel(b.volume.type));
  block.resize(voxels * sizeof(std::uint32_t));
  s.readInto("SEGM", block.data(), block.size());
  for (std::size_t i = 0; i < voxels; ++i) {  // global ids of the tree's segments (an engine's rank-local arcs renumbered)
    std::uint32_t segment = 0;
    std::memcpy(&segment, block.data() + i * sizeof segment, sizeof segment);
    if (segment >= segments)
      throw InputError(what, "corrupt: a voxel's segment " + std::to_string(segment) + " is not one of the tree's " +
                                 std::to_string(segments));
  }
  copyBlock(g, brick, sizeof(std::uint32_t), block.data(), b.voxelSegment.data(), false);
  take("LABL", b.labels.data(), sizeof(lwv::BranchId));
}

/// Every label names a branch of the simplified list; else refused naming the brick that holds it.
void checkLabelsByBrick(const Bundle& b, const BrickGrid& g, const fs::path& folder) {
  const std::size_t branches = b.branches.size();
  for (std::size_t v = 0; v < b.labels.size(); ++v) {
    if (b.labels[v] < branches) continue;
    const std::size_t x = v % g.dims[0], y = v / g.dims[0] % g.dims[1], z = v / (std::size_t{g.dims[0]} * g.dims[1]);
    const std::array<std::uint32_t, 3> brick{static_cast<std::uint32_t>(x / g.edge), static_cast<std::uint32_t>(y / g.edge),
                                             static_cast<std::uint32_t>(z / g.edge)};
    throw InputError((folder / BrickGrid::fileOf(brick)).string(), "corrupt: a label " + std::to_string(b.labels[v]) +
                                                                         " is not one of the " + std::to_string(branches) + " branches");
  }
}

}  // namespace

bool isAssembledBundle(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::is_regular_file(path / kManifest, ec);
}

void writeAssembledBundle(const Bundle& b, const fs::path& given, std::uint32_t brick) {
  const std::string what = given.string();
  const fs::path folder = given.has_filename() ? given : given.parent_path();  // "out/" is the folder "out"
  if (folder.empty()) throw InputError("-o", "names no folder");
  if (brick < kSmallestBrick || brick > kLargestBrick)
    throw InputError(what, "a brick edge of " + std::to_string(brick) + ", not 8 to 1024");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(folder, ec))) throw InputError(what, "exists already (an assembled bundle is written into a new folder)");
  const fs::path staging = stagingBeside(folder);
  fs::remove_all(staging, ec);
  // Not create_directories: a folder whose parent is missing is refused, and nothing is left.
  if (!fs::create_directory(staging, ec) || !fs::create_directory(staging / "bricks", ec)) {
    const std::string why = ec ? ec.message() : std::string("a file of its name is in the way");
    fs::remove_all(staging, ec);
    throw InputError(what, "cannot create the folder: " + why);
  }
  try {
    const BrickGrid g(b.volume.dims, brick);
    writeTree(b, staging / kTreeFile);
    g.forEach([&](const std::array<std::uint32_t, 3>& k) { writeBrick(b, g, k, staging / BrickGrid::fileOf(k)); });
    std::ofstream manifest(staging / kManifest);
    manifest << nlohmann::json{{"format", kFormatName}, {"version", kManifestVersion}, {"brick", brick},
                               {"bricks", g.count}, {"tree", kTreeFile}}
                    .dump(2)
             << "\n";
    manifest.close();
    if (!manifest) throw InputError(what, "cannot write " + std::string(kManifest));
    fs::rename(staging, folder, ec);
    if (ec) throw InputError(what, "cannot put the folder in place: " + ec.message());
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

Bundle readAssembledBundle(const fs::path& folder) {
  const Manifest m = manifestOf(folder);
  const std::string treeWhat = m.tree.string();
  const BundleSections tree(m.tree, treeWhat);
  Bundle b = bundle_parts::headOf(tree, treeWhat);
  const std::uint64_t n = checkedVoxelCount(b.volume.dims, treeWhat);
  const BrickGrid g(b.volume.dims, m.edge);
  if (g.count != m.bricks)
    throw InputError((folder / kManifest).string(), "its brick grid does not cover the tree's volume of " +
                                                        std::to_string(b.volume.dims[0]) + "×" + std::to_string(b.volume.dims[1]) +
                                                        "×" + std::to_string(b.volume.dims[2]) + " voxels");
  const std::size_t voxelBytes = lwv::bytesPerVoxel(b.volume.type);
  const std::uint64_t largestBlock = std::uint64_t{m.edge} * m.edge * m.edge * sizeof(std::uint32_t);
  memory::ensureFits(folder.string(), "reading the bundle",
                     n * (voxelBytes + sizeof(std::uint32_t) + sizeof(lwv::BranchId)) + largestBlock + bundle_parts::listsNeed(tree));
  std::uint64_t segments = 0;
  try {
    segments = nlohmann::json::parse(tree.payload("META")).at("segments").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(treeWhat, std::string("corrupt metadata: ") + e.what());
  }
  b.volume.bytes.resize(n * voxelBytes);
  b.voxelSegment.resize(n);
  b.labels.resize(n);
  std::string block;
  g.forEach([&](const std::array<std::uint32_t, 3>& k) { readBrick(b, g, k, folder, segments, block); });
  bundle_parts::finalizeVoxels(b, treeWhat);
  bundle_parts::readLists(tree, b, treeWhat);  // (checks the segments' count against META's too)
  checkLabelsByBrick(b, g, folder);
  bundle_parts::readSusan(tree, b, treeWhat);
  return b;
}

}  // namespace lwv::kernel
