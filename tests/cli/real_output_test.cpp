// Issue 22: what lwv writes, checked against an independent reason — an analytic image of a
// constant box, the known extrema of a synthetic scene, the colour a stroke asked for — rather
// than only its exit code, its determinism or its row counts.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include <lwv/camera.hpp>

#include "../gestures/stroke_generator.hpp"
#include "png_file.hpp"
#include "run_command.hpp"

using lwv::test::Png;
using lwv::test::readPng;
using lwv::test::runLwv;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

// A path in single quotes for the shell (a name of its own: std::quoted is found for strings).
std::string arg(const std::filesystem::path& p) { return lwv::test::quoted(p); }

template <typename T>
void writeVolume(const std::filesystem::path& file, const std::vector<T>& voxels) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size() * sizeof(T)));
}

template <typename T, typename F>
std::vector<T> sampled(lwv::Dims d, F f) {
  std::vector<T> v(lwv::voxelCount(d));
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y)
      for (std::uint32_t x = 0; x < d[0]; ++x) v[lwv::voxelIndex(d, x, y, z)] = static_cast<T>(f(x, y, z));
  return v;
}

// The sRGB encoding of a linear value, as 8 bits (IEC 61966-2-1).
int srgb8(double linear) {
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<int>(std::lround(255 * s));
}

std::string preprocess(const TempDir& dir, const std::filesystem::path& raw, const std::string& flags = "") {
  const std::string bundle = (dir / (raw.stem().string() + ".lwv")).string();
  const auto r = runLwv("preprocess " + arg(raw) + " -o " + arg(bundle) + " " + flags);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return bundle;
}

Png render(const TempDir& dir, const std::string& bundle, const std::string& flags) {
  const auto png = dir / "r.png";
  std::filesystem::remove(png);
  const auto r = runLwv("render " + arg(bundle) + " -o " + arg(png) + " " + flags);
  EXPECT_EQ(r.exitCode, 0) << flags << "\n" << r.err;
  return readPng(png);
}

int alphaAt(const Png& p, std::uint32_t x, std::uint32_t y) { return p.at(x, y)[3]; }
int centreAlpha(const Png& p) { return alphaAt(p, p.width / 2, p.height / 2); }

// The covered pixels of the middle row.
int coveredWidth(const Png& p) {
  int n = 0;
  for (std::uint32_t x = 0; x < p.width; ++x) n += alphaAt(p, x, p.height / 2) > 0;
  return n;
}

}  // namespace

// A constant 17³ box under a constant TF (colour (1, 0.5, 0.25), opacity 0.1 per voxel): every
// ray parallel to z crosses 16 voxels, so its opacity is 1 − 0.9^16 whatever the step, the
// quality or the image scale; each render option then changes the image in a way known in advance.
TEST(CliRenderOutput, EachRenderOptionChangesTheImageOfAConstantBoxAsItShould) {
  TempDir dir;
  const lwv::Dims d{17, 17, 17};
  const auto raw = dir / "box_17x17x17_uint8.raw";
  writeVolume(raw, sampled<std::uint8_t>(d, [](auto, auto, auto) { return 100; }));
  const std::string bundle = preprocess(dir, raw);
  writeFile(dir / "tf.json", R"({"points":[[0,1,0.5,0.25,0.1],[1,1,0.5,0.25,0.1]]})");
  const std::string base = "--width 64 --height 64 --no-shade --tf " + arg(dir / "tf.json");
  const double full = 1 - std::pow(0.9, 16);
  const int fullAlpha = static_cast<int>(std::lround(255 * full));

  const Png ortho = render(dir, bundle, base + " --ortho");
  ASSERT_EQ(ortho.width, 64u);
  EXPECT_NEAR(centreAlpha(ortho), fullAlpha, 1);
  EXPECT_NEAR(ortho.at(32, 32)[0], 255, 1) << "straight colour: the TF's own";
  EXPECT_NEAR(ortho.at(32, 32)[1], srgb8(0.5), 1);
  EXPECT_NEAR(ortho.at(32, 32)[2], srgb8(0.25), 1);
  int covered = 0;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x)
      if (alphaAt(ortho, x, y) > 0) {
        ++covered;
        EXPECT_NEAR(alphaAt(ortho, x, y), fullAlpha, 2) << "--ortho: parallel rays all cross 16 voxels (" << x << "," << y << ")";
      }
  EXPECT_GT(covered, 100);
  EXPECT_EQ(alphaAt(ortho, 0, 0), 0) << "the default background is transparent";

  const Png perspective = render(dir, bundle, base);
  EXPECT_NEAR(centreAlpha(perspective), fullAlpha, 1) << "the centre ray runs along z either way";
  int shorter = 0;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) shorter += alphaAt(perspective, x, y) > 0 && alphaAt(perspective, x, y) < fullAlpha - 10;
  EXPECT_GT(shorter, 20) << "perspective rays off the axis leave through the sides";

  for (const char* same : {" --step 2", " --step 0.1", " --quality reference", " --image-scale 0.5", " --no-skip"}) {
    const Png p = render(dir, bundle, base + " --ortho" + same);
    ASSERT_EQ(p.width, 64u) << same;
    EXPECT_NEAR(centreAlpha(p), fullAlpha, 1) << same << ": the opacity correction is exact for a constant";
  }

  // What the renderer reports it did (--stats): a half-scale image casts a quarter of the rays,
  // --gradient precomputed keeps gradients (shaded: a constant box still asks for them).
  const auto stats = [&](const std::string& flags) {
    const auto r = runLwv("render " + arg(bundle) + " -o " + arg(dir / "s.png") + " " + base + " --ortho --stats " + flags);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  EXPECT_EQ(stats("")["rays"], 64 * 64);
  EXPECT_EQ(stats("--image-scale 0.5")["rays"], 32 * 32);
  EXPECT_EQ(stats("")["gradients"], "on the fly");
  const std::string shaded = "--width 64 --height 64 --tf " + arg(dir / "tf.json") + " --stats";
  const auto gradients = [&](const std::string& mode) {
    const auto r = runLwv("render " + arg(bundle) + " -o " + arg(dir / "s.png") + " " + shaded + " --gradient " + mode);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out)["gradients"].get<std::string>();
  };
  EXPECT_EQ(gradients("precomputed"), "precomputed");
  EXPECT_EQ(gradients("on-the-fly"), "on the fly");

  const Png black = render(dir, bundle, base + " --ortho --background 0,0,0,1");
  for (std::size_t i = 3; i < black.rgba.size(); i += 4) ASSERT_EQ(black.rgba[i], 255) << "an opaque background";
  EXPECT_EQ(black.at(0, 0)[0] + black.at(0, 0)[1] + black.at(0, 0)[2], 0) << "black where the box is not";
  EXPECT_NEAR(black.at(32, 32)[1], srgb8(0.5 * full), 1) << "the box over black: its colour × its opacity";
  EXPECT_NEAR(black.at(32, 32)[2], srgb8(0.25 * full), 1);

  const Png zoomed = render(dir, bundle, base + " --ortho --zoom 0.5");
  EXPECT_NEAR(2 * coveredWidth(zoomed), coveredWidth(ortho), 2) << "--zoom 0.5 halves the box's width on screen";

  const Png early = render(dir, bundle, base + " --ortho --ert 0.5");
  EXPECT_GE(centreAlpha(early), 127) << "the ray stops once its opacity reaches 0.5 …";
  EXPECT_LE(centreAlpha(early), static_cast<int>(255 * (0.5 + (1 - std::sqrt(0.9))) + 1)) << "… within one step of 0.5";
}

// lwv render --tf2d: a wall between values 50 (x ≤ 7) and 250 (x ≥ 8), everything transparent
// in the 1-D tables. A widget over bright intensities and any gradient colours the bright half
// only; one over any intensity and the upper half of the gradient magnitude colours only the
// columns at the wall (the gradient is zero two voxels from it). Fails when the widgets are
// dropped or their second property is ignored.
TEST(CliRenderOutput, TwoDimensionalWidgetsColourOnlyWhatTheirBoxHolds) {
  TempDir dir;
  const lwv::Dims d{16, 8, 8};
  const auto raw = dir / "wall_16x8x8_uint8.raw";
  writeVolume(raw, sampled<std::uint8_t>(d, [](std::uint32_t x, auto, auto) { return x <= 7 ? 50 : 250; }));
  const std::string bundle = preprocess(dir, raw);
  writeFile(dir / "clear.json", R"({"points":[[0,0,0,0,0],[1,0,0,0,0]]})");
  const lwv::Viewport vp{128, 64};
  const std::string base = "--width 128 --height 64 --ortho --no-shade --tf " + arg(dir / "clear.json");
  const auto column = [&](double x) {
    double px = 0, py = 0;
    lwv::projectToPixel(lwv::framingCamera(d, {1, 1, 1}, 0, 0, 1, true), vp, {x, 3.5, 3.5}, px, py);
    return static_cast<std::uint32_t>(px);
  };
  const auto alphaOver = [&](const Png& p, double x) { return alphaAt(p, column(x), 32); };
  ASSERT_EQ(alphaOver(render(dir, bundle, base), 12), 0) << "the 1-D tables alone show nothing";

  writeFile(dir / "bright.json", R"({"property":"gradient","widgets":[{"shape":"rectangle","intensity":[0.9,1],)"
                                 R"("property":[0,1],"color":[1,0,0],"opacity":0.5}]})");
  const Png bright = render(dir, bundle, base + " --tf2d " + arg(dir / "bright.json"));
  for (double x : {9.0, 12.0, 14.5}) {
    EXPECT_GT(alphaOver(bright, x), 200) << "x = " << x << ": bright, inside the widget";
    EXPECT_EQ(bright.at(column(x), 32)[1], 0) << "red";
  }
  for (double x : {1.0, 4.0, 6.5}) EXPECT_EQ(alphaOver(bright, x), 0) << "x = " << x << ": dark, outside the widget";

  writeFile(dir / "wall.json", R"({"property":"gradient","widgets":[{"shape":"rectangle","intensity":[0,1],)"
                               R"("property":[0.5,1],"color":[0,1,0],"opacity":0.5}]})");
  const Png wall = render(dir, bundle, base + " --tf2d " + arg(dir / "wall.json"));
  EXPECT_GT(alphaOver(wall, 7.5), 100) << "the wall: the steepest gradient";
  for (double x : {1.0, 4.0, 11.0, 14.0}) EXPECT_EQ(alphaOver(wall, x), 0) << "x = " << x << ": flat, below the widget";
}

namespace {

// Three blobs in float32, the highest in the middle so that the other two each merge with it:
// narrow and fairly high at x = 6 (0.6, σ 1.2), the highest at x = 18 (1, σ 2), wide and low at
// x = 31 (0.2, σ 3.5). The voxel nearest each centre is √0.5 from it (the centre lies between
// voxels in y and z), so the maxima are h·exp(−0.25/σ²); the saddles between them lie near 0.
struct Blob {
  double x, height, sigma;
};
const Blob kBlobs[3] = {{6, 0.6, 1.2}, {18, 1.0, 2.0}, {31, 0.2, 3.5}};
const lwv::Dims kBlobDims{40, 16, 16};

std::filesystem::path writeBlobs(const TempDir& dir) {
  const auto raw = dir / "blobs_40x16x16_float32.raw";
  writeVolume(raw, sampled<float>(kBlobDims, [](double x, double y, double z) {
                double f = 0;
                for (const auto& b : kBlobs)
                  f += b.height * std::exp(-((x - b.x) * (x - b.x) + (y - 7.5) * (y - 7.5) + (z - 7.5) * (z - 7.5)) / (2 * b.sigma * b.sigma));
                return f;
              }));
  return raw;
}

double peakOf(const Blob& b) { return b.height * std::exp(-0.25 / (b.sigma * b.sigma)); }

// Which blob each branch's maximum is (0, 1, 2; -1 for one that is none of them).
std::multiset<int> blobsOf(const nlohmann::json& branches) {
  std::multiset<int> out;
  for (const auto& b : branches) {
    const double x = static_cast<double>(b["extremum"]["index"].get<std::uint64_t>() % kBlobDims[0]);
    int blob = -1;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(x - kBlobs[i].x) <= 1.0 && b["kind"] != "min") blob = i;
    }
    out.insert(blob);
  }
  return out;
}

nlohmann::json topologyOf(const std::string& bundle) {
  const auto r = runLwv("topology " + arg(bundle) + " --json");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return nlohmann::json::parse(r.out)["branches"];
}

}  // namespace

// preprocess --persistence keeps the branches whose persistence is at least that fraction of the
// range; --measure decides which survive --branches N. A persistence of 0.3 drops the low blob
// (0.2 high); two branches by persistence keep the highest and the narrow one (0.6 against 0.2),
// by volume or hypervolume the highest and the wide one (σ 3.5 against 1.2: 25 times the
// hypervolume). Fails when a flag is ignored or a measure stands for another.
TEST(CliTopologyOutput, PersistenceAndTheMeasureKeepTheBranchesTheBlobsImply) {
  TempDir dir;
  const auto raw = writeBlobs(dir);
  const auto all = topologyOf(preprocess(dir, raw, "--branches 0"));
  ASSERT_EQ(all.size(), 3u) << all.dump();
  EXPECT_EQ(blobsOf(all), (std::multiset<int>{0, 1, 2})) << all.dump();
  for (const auto& b : all) {
    const int blob = *blobsOf(nlohmann::json::array({b})).begin();
    ASSERT_GE(blob, 0) << b.dump();
    EXPECT_EQ(b["kind"] == "root", blob == 1) << "the root runs from the highest maximum";
    EXPECT_NEAR(b["extremum"]["value"].get<double>(), peakOf(kBlobs[blob]), 5e-4) << "blob " << blob << " (the others' tails add up to 2e-4)";
    EXPECT_LT(b["saddle"]["value"].get<double>(), 0.05) << "blob " << blob;
  }
  const auto high = topologyOf(preprocess(dir, raw, "--branches 0 --persistence 0.3"));
  EXPECT_EQ(blobsOf(high), (std::multiset<int>{1, 0})) << high.dump();
  for (const auto& b : high) EXPECT_GE(b["persistence"].get<double>(), 0.3 * peakOf(kBlobs[1]));
  EXPECT_EQ(blobsOf(topologyOf(preprocess(dir, raw, "--branches 2 --measure persistence"))), (std::multiset<int>{1, 0}));
  EXPECT_EQ(blobsOf(topologyOf(preprocess(dir, raw, "--branches 2 --measure hypervolume"))), (std::multiset<int>{1, 2}));
  EXPECT_EQ(blobsOf(topologyOf(preprocess(dir, raw, "--branches 2 --measure volume"))), (std::multiset<int>{1, 2}));
  EXPECT_EQ(blobsOf(topologyOf(preprocess(dir, raw, "--branches 2"))), (std::multiset<int>{1, 2})) << "hypervolume: the default";
}

// lwv bench topology|susan|inference, quick (one repeat): the shape of what they report, and the
// figures that follow from the input. A ball centred in a 16³ box has one maximum and a minimum in
// each of the eight corners, joined by seven saddles: 16 critical nodes, 8 branches unsimplified.
// The SUSAN mask of radius 2 is the 27 offsets of the 3×3×3 cube (the lattice points nearer than
// 2); inference strokes 200 pixels. Timings are only required to be positive: nothing is timed.
TEST(CliBenchOutput, TopologySusanAndInferenceReportWhatTheirInputImplies) {
  TempDir dir;
  const auto ball = dir / "ball_16x16x16_float32.raw";
  writeVolume(ball, sampled<float>({16, 16, 16}, [](double x, double y, double z) {
                return std::exp(-((x - 7.5) * (x - 7.5) + (y - 7.5) * (y - 7.5) + (z - 7.5) * (z - 7.5)) / 18);
              }));
  auto r = runLwv("bench topology " + arg(ball) + " --repeat 1 --json --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["dims"], nlohmann::json({16, 16, 16}));
  EXPECT_EQ(j["voxels"], 4096);
  EXPECT_EQ(j["full_branches"], 8) << "one maximum, eight corner minima";
  EXPECT_EQ(j["critical_nodes"], 16) << "and the seven saddles joining the minima";
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["repeat"], 1);
  EXPECT_GT(j["median_total_seconds"].get<double>(), 0.0);
  for (const auto& [stage, seconds] : j["median_seconds"].items()) EXPECT_GE(seconds.get<double>(), 0.0) << stage;

  const auto raw = writeBlobs(dir);
  r = runLwv("bench susan " + arg(raw) + " --radius 2 --repeat 1");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mask_voxels"], 27);
  EXPECT_EQ(j["dims"], nlohmann::json({40, 16, 16}));
  EXPECT_NEAR(j["voxels_per_second"].get<double>() * j["median_seconds"].get<double>(), 40 * 16 * 16, 1.0);

  const std::string bundle = preprocess(dir, raw, "--branches 3");
  r = runLwv("bench inference " + arg(bundle) + " --repeat 1 --json --width 160 --height 96 --ortho");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["stroke_pixels"], 200);
  EXPECT_GT(j["seeds"].get<int>(), 0) << "the stroke crosses the blobs";
  EXPECT_LE(j["seeds"].get<int>(), 200) << "seeds are stroke pixels";
  EXPECT_GT(j["samples"].get<int>(), 0);
  EXPECT_LT(j["working_branch"].get<int>(), 3);
  for (const char* part : {"graph_cut", "trace", "infer", "total"}) EXPECT_GE(j["median_ms"][part].get<double>(), 0.0) << part;
  EXPECT_EQ(runLwv("bench susan " + arg(raw) + " --radius 0").exitCode, 2) << "a usage error";
}

namespace {

// Three blobs along x (as tests/support/blob_scenes.hpp, the middle one stretched along x and y), uint8,
// preprocessed to three branches; the branch of each blob from its extremum.
struct ThreeBlobs {
  std::string bundle;
  int branchOf[3] = {-1, -1, -1};
  int rootBlob = -1;  ///< the blob whose maximum the root branch runs from (the three are equally high)
};

ThreeBlobs threeBlobs(const TempDir& dir) {
  const lwv::Dims d{48, 16, 16};
  const auto raw = dir / "three_48x16x16_uint8.raw";
  writeVolume(raw, sampled<std::uint8_t>(d, [](double x, double y, double z) {
                double f = 0;
                for (double cx : {8.0, 24.0, 40.0}) {
                  // The middle one stretched: variances 2 : 3 : 1 along x, y and z, so that each view shows another shape.
                  const double sx = cx == 24.0 ? 2.0 : 1.0, sy = cx == 24.0 ? 3.0 : 1.0;
                  f = std::max(f, 250.0 * std::exp(-((x - cx) * (x - cx) / sx + (y - 7.5) * (y - 7.5) / sy + (z - 7.5) * (z - 7.5)) / 12.0));
                }
                return std::lround(f);
              }));
  ThreeBlobs s;
  s.bundle = preprocess(dir, raw, "--branches 3 --measure persistence");
  const auto branches = topologyOf(s.bundle);
  for (const auto& b : branches) {
    if (b["kind"] == "min") continue;
    const int blob = static_cast<int>(std::lround((static_cast<double>(b["extremum"]["index"].get<std::uint64_t>() % 48) - 8) / 16));
    s.branchOf[std::clamp(blob, 0, 2)] = b["id"].get<int>();
    if (b["kind"] == "root") s.rootBlob = std::clamp(blob, 0, 2);
  }
  return s;
}

// The pixel of an index-space point in the command line's view (orthographic, azimuth 0).
std::pair<double, double> pixelOf(const lwv::Viewport& vp, const lwv::Vec3& p) {
  double px = 0, py = 0;
  lwv::projectToPixel(lwv::framingCamera({48, 16, 16}, {1, 1, 1}, 0, 0, 1, true), vp, p, px, py);
  return {px, py};
}

std::string points(const std::vector<std::pair<double, double>>& ps) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [x, y] : ps) j.push_back({x, y});
  return j.dump();
}

}  // namespace

// lwv apply, checked against what the stroke asked for: a colorize stroke of strength 1 over the
// middle blob turns its branch's entries blue — the target itself — and leaves every entry of
// the other branches as the empty session has them; the report names that branch (found from
// the blob's extremum, not from the editor), and the image is blue over the middle blob and
// unchanged over the others.
TEST(CliApplyOutput, AColorizeStrokeRecoloursTheBranchUnderItAloneAndTheReportNamesIt) {
  TempDir dir;
  const auto blobs = threeBlobs(dir);
  ASSERT_TRUE(blobs.branchOf[0] >= 0 && blobs.branchOf[1] >= 0 && blobs.branchOf[2] >= 0);
  const lwv::Viewport vp{384, 128};
  const auto [cx, cy] = pixelOf(vp, {24, 7.5, 7.5});
  writeFile(dir / "none.json", R"({"version":1,"operations":[]})");
  writeFile(dir / "blue.json", R"({"version":1,"operations":[{"tool":"colorize","color":[0,0,1],"strength":1,"points":)" +
                                   points({{cx - 3, cy}, {cx, cy + 1}, {cx + 3, cy}}) + "}]}");
  const std::string view = " --width 384 --height 128 --ortho --no-shade";
  for (const std::string name : {"none", "blue"}) {
    const auto r = runLwv("apply " + arg(blobs.bundle) + " --session " + arg(dir / (name + ".json")) + " -o " +
                          arg(dir / (name + ".png")) + view + " --dump-tf " + arg(dir / (name + "-tf.json")) +
                          " --report " + arg(dir / (name + "-report.json")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const auto before = nlohmann::json::parse(lwv::test::readFile(dir / "none-tf.json"))["branches"];
  const auto after = nlohmann::json::parse(lwv::test::readFile(dir / "blue-tf.json"))["branches"];
  const int b = blobs.branchOf[1];
  int changed = 0, reached = 0;
  const auto distanceToBlue = [](const nlohmann::json& e) {
    return std::hypot(e[0].get<double>(), e[1].get<double>(), e[2].get<double>() - 1.0);
  };
  for (std::size_t row = 0; row < after.size(); ++row)
    for (std::size_t bin = 0; bin < after[row]["rgba"].size(); ++bin) {
      const auto& e = after[row]["rgba"][bin];
      const auto& was = before[row]["rgba"][bin];
      if (e == was) continue;
      EXPECT_EQ(static_cast<int>(row), b) << "only the middle blob's branch changes (bin " << bin << ")";
      EXPECT_LT(distanceToBlue(e), distanceToBlue(was)) << "bin " << bin << " moves toward blue";
      EXPECT_EQ(e[3], was[3]) << "colorize leaves opacity alone";
      reached += distanceToBlue(e) < 1e-4;
      ++changed;
    }
  // Strength 1 reaches the target itself inside the stroke's value range; only the feathered
  // bins at its ends (a few of them) stop short.
  EXPECT_GE(reached, changed - 6) << reached << " of " << changed << " bins are blue";
  EXPECT_GT(changed, 10) << "the blob's value range";
  const auto report = nlohmann::json::parse(lwv::test::readFile(dir / "blue-report.json"))["operations"];
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0]["branches"], nlohmann::json::array({b}));
  EXPECT_GT(report[0]["pixels"].get<int>(), 0);

  const Png none = readPng(dir / "none.png"), blue = readPng(dir / "blue.png");
  ASSERT_FALSE(none.empty() || blue.empty());
  const auto centre = blue.at(static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy));
  EXPECT_GT(centre[3], 50);
  EXPECT_GT(centre[2], 3 * std::max(centre[0], centre[1])) << "blue over the middle blob";
  for (double x : {8.0, 40.0}) {
    const auto [px, py] = pixelOf(vp, {x, 7.5, 7.5});
    const auto* p = blue.at(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py));
    const auto* q = none.at(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py));
    EXPECT_TRUE(std::equal(p, p + 4, q)) << "blob at x = " << x << " unchanged";
  }

  // --label-mode and --gradient reach the renderer. With one table for every branch the label
  // mode cannot show, so an outer blob's branch is made opaque blue at every value while the
  // rest keep the default (transparent at the low values where the branches meet): classified
  // labels blend the two there, nearest labels keep a hard edge. Precomputed gradients give other
  // normals than central differences of the interpolated field, so other colours, and the same
  // opacities: shading never changes opacity.
  const int edgeBlob = blobs.rootBlob == 0 ? 2 : 0;  // an outer blob that is not the root (the root holds the background)
  writeFile(dir / "edge.json", R"({"version":1,"operations":[{"command":"set-tf","points":[[0,0,0,1,0.5],[1,0,0,1,0.5]],"branches":[)" +
                                   std::to_string(blobs.branchOf[edgeBlob]) + "]}]}");
  const auto applied = [&](const std::string& flags) {
    const auto png = dir / "flags.png";
    std::filesystem::remove(png);
    const auto r = runLwv("apply " + arg(blobs.bundle) + " --session " + arg(dir / "edge.json") + " -o " + arg(png) +
                          " --width 384 --height 128 --ortho " + flags);
    EXPECT_EQ(r.exitCode, 0) << flags << "\n" << r.err;
    return readPng(png);
  };
  const Png nearest = applied("--no-shade --label-mode nearest"), classified = applied("--no-shade --label-mode classified");
  ASSERT_FALSE(nearest.empty() || classified.empty());
  int differ = 0;
  for (std::size_t i = 0; i < nearest.rgba.size(); ++i) differ += nearest.rgba[i] != classified.rgba[i];
  EXPECT_GT(differ, 20) << "classified labels blend across the blue branch's boundary";
  const auto bluish = [](const Png& p) {
    int n = 0;
    for (std::size_t i = 0; i < p.rgba.size(); i += 4) n += p.rgba[i + 3] > 0 && p.rgba[i + 2] > p.rgba[i] + 8 && p.rgba[i + 2] > p.rgba[i + 1] + 8;
    return n;
  };
  EXPECT_GT(bluish(classified), bluish(nearest)) << "the blue branch's colour reaches into its neighbours' voxels only when classified";
  EXPECT_TRUE(std::equal(nearest.at(0, 0), nearest.at(0, 0) + 4, classified.at(0, 0))) << "and nothing where nothing is";
  const Png onTheFly = applied("--gradient on-the-fly"), precomputed = applied("--gradient precomputed");
  int colourDiffers = 0, alphaDiffers = 0;
  for (std::size_t i = 0; i < onTheFly.rgba.size(); ++i) {
    const int d = std::abs(onTheFly.rgba[i] - precomputed.rgba[i]);
    (i % 4 == 3 ? alphaDiffers : colourDiffers) += i % 4 == 3 ? d > 1 : d > 0;
  }
  EXPECT_GT(colourDiffers, 100) << "--gradient precomputed shades with other normals";
  EXPECT_EQ(alphaDiffers, 0) << "shading changes colour, never opacity";
}

namespace {

// The alpha-weighted centre and spread (root mean square distance: overall, across and down) of a
// picture, in pixels.
struct Spot {
  double x = 0, y = 0, spread = 0, across = 0, down = 0, weight = 0;
};

Spot spotOf(const Png& p) {
  Spot s;
  for (std::uint32_t y = 0; y < p.height; ++y)
    for (std::uint32_t x = 0; x < p.width; ++x) {
      const double w = alphaAt(p, x, y);
      s.x += w * (x + 0.5), s.y += w * (y + 0.5), s.weight += w;
    }
  if (s.weight == 0) return s;
  s.x /= s.weight, s.y /= s.weight;
  for (std::uint32_t y = 0; y < p.height; ++y)
    for (std::uint32_t x = 0; x < p.width; ++x) {
      s.across += alphaAt(p, x, y) * (x + 0.5 - s.x) * (x + 0.5 - s.x);
      s.down += alphaAt(p, x, y) * (y + 0.5 - s.y) * (y + 0.5 - s.y);
    }
  s.spread = std::sqrt((s.across + s.down) / s.weight);
  s.across = std::sqrt(s.across / s.weight), s.down = std::sqrt(s.down / s.weight);
  return s;
}

}  // namespace

// lwv apply --ghost-out: an arrow over the selected middle blob opens a ghost view, written as
// its own PNG, which shows that blob alone and frames it — its centre at the image's centre,
// though the blob sits a third of the way along the volume — and whose own camera flags act on
// it: --ghost-zoom 2 doubles its size, --ghost-pan moves it against the pan, and the azimuth and
// elevation turn it as the blob's three different widths show. Without an arrow there is no ghost view to write.
TEST(CliApplyOutput, TheGhostViewShowsItsBranchAloneFramedAndTakesItsOwnCamera) {
  TempDir dir;
  const auto blobs = threeBlobs(dir);
  const lwv::Viewport vp{384, 128};
  const auto [cx, cy] = pixelOf(vp, {24, 7.5, 7.5});
  lwv::test::StrokeStyle style;
  style.cx = cx, style.cy = cy, style.scale = 0.6;
  std::vector<std::pair<double, double>> arrow;
  for (const auto& p : lwv::test::makeStroke("arrow", style).points) arrow.emplace_back(p.x, p.y);
  writeFile(dir / "ghost.json", R"({"version":1,"operations":[{"tool":"magic-wand","points":)" +
                                    points({{cx, cy}, {cx + 2, cy + 1}}) + R"(},{"sketch":)" + points(arrow) + "}]}");
  const std::string view = " --width 384 --height 128 --ortho --no-shade";
  const auto ghost = [&](const std::string& flags) {
    const auto out = dir / "ghost.png";
    std::filesystem::remove(out);
    const auto r = runLwv("apply " + arg(blobs.bundle) + " --session " + arg(dir / "ghost.json") + " -o " +
                          arg(dir / "main.png") + view + " --ghost-out " + arg(out) + " " + flags);
    EXPECT_EQ(r.exitCode, 0) << flags << "\n" << r.err;
    return readPng(out);
  };
  const Png framed = ghost("");
  ASSERT_EQ(framed.width, 384u);
  const Spot s = spotOf(framed);
  ASSERT_GT(s.weight, 0) << "the ghost view shows something";
  EXPECT_NEAR(s.x, 192, 3) << "framed on its blob, not on the volume (the blob is at column " << cx << ")";
  EXPECT_NEAR(s.y, 64, 3);
  const Png main = readPng(dir / "main.png");
  const auto [lx, ly] = pixelOf(vp, {8, 7.5, 7.5});
  EXPECT_GT(main.at(static_cast<std::uint32_t>(lx), static_cast<std::uint32_t>(ly))[3], 50) << "the main view keeps the other blobs";
  int others = 0;  // the ghost view's pixels far from its centre: only its blob is in it
  for (std::uint32_t y = 0; y < framed.height; ++y)
    for (std::uint32_t x = 0; x < framed.width; ++x) others += std::abs(x + 0.5 - s.x) > 3 * s.spread && alphaAt(framed, x, y) > 0;
  EXPECT_EQ(others, 0) << "the other blobs are hidden in the ghost view";

  const Spot zoomed = spotOf(ghost("--ghost-zoom 2"));
  EXPECT_NEAR(zoomed.spread, 2 * s.spread, 0.15 * s.spread) << "--ghost-zoom 2";
  EXPECT_NEAR(zoomed.x, 192, 3);
  const Spot panned = spotOf(ghost("--ghost-pan 0.5,0"));
  EXPECT_LT(panned.x, s.x - 5) << "panning the camera right moves the blob left";
  EXPECT_NEAR(panned.y, s.y, 2);
  const Spot raised = spotOf(ghost("--ghost-pan 0,0.5"));
  EXPECT_GT(raised.y, s.y + 5) << "panning the camera up moves the blob down the image";
  EXPECT_NEAR(raised.x, s.x, 2);
  // The blob's variances are 2 : 3 : 1 along x, y, z: from the front (x across, y down) it is
  // taller than wide; from the side (azimuth 90°: z across) narrower still; from above
  // (elevation 90°: x across, z down) wider than tall.
  EXPECT_GT(s.down, 1.1 * s.across) << "from the front";
  const Spot side = spotOf(ghost("--ghost-azimuth 90"));
  EXPECT_NEAR(side.x, 192, 3) << "seen from the side: still framed";
  EXPECT_LT(side.across, 0.85 * s.across) << "z across is narrower than x";
  EXPECT_NEAR(side.down, s.down, 0.1 * s.down) << "y down as before";
  const Spot above = spotOf(ghost("--ghost-elevation 90"));
  EXPECT_NEAR(above.x, 192, 3) << "seen from above: still framed";
  EXPECT_GT(above.across, 1.15 * above.down) << "x across, z down";

  writeFile(dir / "plain.json", R"({"version":1,"operations":[]})");
  const auto r = runLwv("apply " + arg(blobs.bundle) + " --session " + arg(dir / "plain.json") + " -o " +
                        arg(dir / "p.png") + view + " --ghost-out " + arg(dir / "g.png"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("no ghost view is open"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.png")) << "all outputs or none";
}
