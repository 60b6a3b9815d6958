// Lit-sphere styles: one shared light, contour band and central transparency at their radii, the cache.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/input_error.hpp"
#include "render/styles/lit_sphere.hpp"
#include "render/styles/style_json.hpp"

using namespace lwv::kernel;

namespace {

// The pixel of the map where the (straight) luminance is largest.
std::pair<int, int> brightest(const lwv::Image& m) {
  double best = -1;
  std::pair<int, int> at{0, 0};
  for (std::uint32_t j = 0; j < m.height; ++j)
    for (std::uint32_t i = 0; i < m.width; ++i) {
      const float* p = m.pixel(i, j);
      if (!(p[3] > 0)) continue;
      const double l = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / p[3];
      if (l > best) best = l, at = {static_cast<int>(i), static_cast<int>(j)};
    }
  return at;
}

double radiusOf(const lwv::Image& m, std::uint32_t i, std::uint32_t j) {
  const double u = 2.0 * (i + 0.5) / m.width - 1, v = 1 - 2.0 * (j + 0.5) / m.height;
  return std::sqrt(u * u + v * v);
}

}  // namespace

TEST(LitSphere, TheSharedLightRelightsEveryStyleTheSameWay) {
  for (const lwv::Vec3& light : {lwv::Vec3{-0.4, 0.5, 0.77}, lwv::Vec3{0.7, -0.2, 0.68}, lwv::Vec3{0, 0, 1}}) {
    // The highlight of every style sits where the one light puts it: at the half vector's
    // projection (the viewer at +z), whatever the style's colour and shininess.
    LitSphereStyle gloss, satin;
    gloss.ambient = satin.ambient = gloss.diffuse = satin.diffuse = 0;
    gloss.specular = 1, gloss.shininess = 64, gloss.color = {0.1f, 0.2f, 0.8f};
    satin.specular = 0.5, satin.shininess = 12, satin.color = {0.9f, 0.6f, 0.1f};
    const auto H = lwv::normalized({light[0], light[1], light[2] + 1});
    for (const auto& style : {gloss, satin}) {
      const auto at = brightest(generateSphereMap(style, light, 64));
      const double u = 2.0 * (at.first + 0.5) / 64 - 1, v = 1 - 2.0 * (at.second + 0.5) / 64;
      EXPECT_NEAR(u, H[0], 1.5 / 32);
      EXPECT_NEAR(v, H[1], 1.5 / 32);
    }
    // The diffuse shading is the same for every colour: two styles' maps are proportional pixel by pixel.
    LitSphereStyle red, grey;
    red.color = {0.8f, 0.f, 0.f}, grey.color = {0.4f, 0.4f, 0.4f};
    red.specular = grey.specular = 0;
    const auto r = generateSphereMap(red, light, 32), g = generateSphereMap(grey, light, 32);
    for (std::size_t k = 0; k < r.rgba.size(); k += 4) ASSERT_NEAR(r.rgba[k], 2.f * g.rgba[k], 1e-6);
  }
  EXPECT_THROW(generateSphereMap(LitSphereStyle{}, {0, 0, 0}, 8), InputError) << "a light needs a direction";
}

TEST(LitSphere, ContourBandAndCentralTransparencySitAtTheirRadii) {
  LitSphereStyle s;
  s.contour = true, s.contourColor = {1.f, 0.f, 0.f}, s.contourWidth = 0.2;
  const auto m = generateSphereMap(s, defaultStyleLight(), 128);
  for (std::uint32_t j = 0; j < 128; j += 3)
    for (std::uint32_t i = 0; i < 128; i += 3) {
      const double r = radiusOf(m, i, j);
      const float* p = m.pixel(i, j);
      if (r > 1.0) {
        EXPECT_EQ(p[3], 0.f) << "transparent outside the disc";
      } else if (r >= 0.8 + 1e-9) {
        EXPECT_TRUE(p[0] == 1.f && p[1] == 0.f && p[3] == 1.f) << "contour colour at r = " << r;
      } else if (r < 0.78) {
        EXPECT_GT(p[1], 0.f) << "shaded inside the band, r = " << r;
      }
    }
  LitSphereStyle c;
  c.centralTransparency = true, c.transparencyRadius = 0.5, c.transparencyBand = 0.2;
  const auto t = generateSphereMap(c, defaultStyleLight(), 128);
  for (std::uint32_t j = 0; j < 128; j += 2)
    for (std::uint32_t i = 0; i < 128; i += 2) {
      const double r = radiusOf(t, i, j);
      if (r > 1.0) continue;
      const float a = t.pixel(i, j)[3];
      if (r <= 0.3) {
        EXPECT_EQ(a, 0.f) << "clear at the centre, r = " << r;
      }
      if (r >= 0.7) {
        EXPECT_EQ(a, 1.f) << "opaque beyond radius + band, r = " << r;
      }
      if (std::abs(r - 0.5) < 0.005) {
        EXPECT_NEAR(a, 0.5f, 0.03) << "half at the radius";
      }
    }
}

TEST(LitSphere, MapsAreRegeneratedOnlyWhenAStyleOrTheLightChanges) {
  SphereMapCache cache;
  LitSphereStyle a, b;
  b.color = {0.2f, 0.3f, 0.4f};
  cache.maps({a, b}, defaultStyleLight(), 16);
  EXPECT_EQ(cache.generated(), 2u);
  cache.maps({a, b}, defaultStyleLight(), 16);
  EXPECT_EQ(cache.generated(), 2u) << "nothing changed";
  b.specular = 0.9;
  cache.maps({a, b}, defaultStyleLight(), 16);
  EXPECT_EQ(cache.generated(), 3u) << "only the changed style";
  const auto& relit = cache.maps({a, b}, {0, 0, 1}, 16);
  EXPECT_EQ(cache.generated(), 5u) << "a new light re-lights every style";
  EXPECT_EQ(relit.size(), 2u);
}

TEST(LitSphere, StylesRoundTripThroughJsonAndBadOnesAreRefused) {
  LitSphereStyle s;
  s.color = {0.25f, 0.5f, 0.75f}, s.contour = true, s.contourWidth = 0.1, s.centralTransparency = true;
  EXPECT_TRUE(parseLitSphereStyle(litSphereStyleJson(s), "style") == s);
  EXPECT_THROW(parseLitSphereStyle(nlohmann::json{{"colour", {1, 0, 0}}}, "style"), InputError);
  EXPECT_THROW(parseLitSphereStyle(nlohmann::json{{"color", {2, 0, 0}}}, "style"), InputError);
  EXPECT_THROW(parseLitSphereStyle(nlohmann::json{{"shininess", 0}}, "style"), InputError);
  EXPECT_THROW(parseLitSphereStyle(nlohmann::json{{"texture", "/nonexistent.png"}}, "style"), InputError);
}
