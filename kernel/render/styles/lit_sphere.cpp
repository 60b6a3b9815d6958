#include "render/styles/lit_sphere.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"
#include "core/io/bounded_read.hpp"

namespace lwv::kernel {

namespace {

double smoothstep(double e0, double e1, double x) {
  if (e1 <= e0) return x < e0 ? 0.0 : 1.0;
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

struct Texture {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgb;  // linear
  std::array<float, 3> at(double s, double t) const {  // s, t in [0,1], t down; nearest
    const auto x = std::min<std::uint32_t>(width - 1, static_cast<std::uint32_t>(s * width));
    const auto y = std::min<std::uint32_t>(height - 1, static_cast<std::uint32_t>(t * height));
    const float* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

float srgbToLinear(std::uint8_t v) {
  const double c = v / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

constexpr std::uint32_t kMaxTextureSide = 8192;

Texture readTexture(const std::string& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  // Through the bounded reader: a FIFO or a device as --texture is refused instead of read forever.
  std::string data;
  try {
    data = readBoundedFile(file);
  } catch (const InputError& e) {
    throw InputError(file, "cannot read the texture: " + e.reason());
  }
  if (!png_image_begin_read_from_memory(&image, data.data(), data.size()))
    throw InputError(file, std::string("cannot read the texture: ") + image.message);
  if (image.width > kMaxTextureSide || image.height > kMaxTextureSide) {  // a small file can claim a huge image
    png_image_free(&image);
    throw InputError(file, "the texture is larger than " + std::to_string(kMaxTextureSide) + " pixels a side");
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> bytes(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, bytes.data(), 0, nullptr)) {
    png_image_free(&image);
    throw InputError(file, std::string("cannot read the texture: ") + image.message);
  }
  Texture t;
  t.width = image.width, t.height = image.height;
  t.rgb.resize(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) t.rgb[i] = srgbToLinear(bytes[i]);
  if (t.width == 0 || t.height == 0) throw InputError(file, "the texture is empty");
  return t;
}

}  // namespace

void checkStyle(const LitSphereStyle& s, const std::string& what) {
  for (float c : s.color)
    if (!(c >= 0 && c <= 1)) throw InputError(what, "the style's colour components must lie in [0,1]");
  for (float c : s.contourColor)
    if (!(c >= 0 && c <= 1)) throw InputError(what, "the contour colour components must lie in [0,1]");
  for (double k : {s.ambient, s.diffuse, s.specular})
    if (!(k >= 0 && k <= 4)) throw InputError(what, "ambient, diffuse and specular must lie in [0, 4]");
  if (!(s.shininess >= 1 && s.shininess <= 1024)) throw InputError(what, "the shininess must lie in [1, 1024]");
  if (!(s.contourWidth >= 0 && s.contourWidth <= 1)) throw InputError(what, "the contour width is a fraction of the radius, [0,1]");
  if (!(s.transparencyRadius >= 0 && s.transparencyRadius <= 1 && s.transparencyBand >= 0 && s.transparencyBand <= 1))
    throw InputError(what, "the central transparency's radius and band are fractions of the radius, [0,1]");
}

lwv::Vec3 checkedLight(const lwv::Vec3& light, const std::string& what) {
  const double length = std::sqrt(lwv::dot(light, light));
  if (!(length > 1e-9) || !std::isfinite(length)) throw InputError(what, "the light direction must be a finite, non-zero vector");
  return {light[0] / length, light[1] / length, light[2] / length};
}

lwv::Image generateSphereMap(const LitSphereStyle& style, const lwv::Vec3& lightDirection, std::uint32_t size) {
  checkStyle(style, "style");
  const lwv::Vec3 L = checkedLight(lightDirection, "style light");
  const lwv::Vec3 H = lwv::normalized({L[0], L[1], L[2] + 1.0});  // Blinn's half vector with the viewer at +z
  Texture texture;
  if (!style.texture.empty()) texture = readTexture(style.texture);
  lwv::Image map(size, size);
  for (std::uint32_t j = 0; j < size; ++j)
    for (std::uint32_t i = 0; i < size; ++i) {
      const double u = 2.0 * (i + 0.5) / size - 1.0, v = 1.0 - 2.0 * (j + 0.5) / size;
      const double r = std::sqrt(u * u + v * v);
      float* px = &map.rgba[(static_cast<std::size_t>(j) * size + i) * 4];
      if (r > 1.0) continue;  // outside the sphere: transparent
      const lwv::Vec3 n{u, v, std::sqrt(std::max(0.0, 1.0 - r * r))};
      std::array<float, 3> base = style.texture.empty() ? style.color : texture.at(0.5 * (u + 1), 0.5 * (1 - v));
      std::array<double, 3> c;
      if (style.contour && r >= 1.0 - style.contourWidth) {
        for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] = style.contourColor[static_cast<std::size_t>(k)];
      } else {
        const double diffuse = std::max(0.0, lwv::dot(n, L));
        const double specular = std::pow(std::max(0.0, lwv::dot(n, H)), style.shininess);
        for (std::size_t k = 0; k < 3; ++k)
          c[k] = std::min(1.0, base[k] * (style.ambient + style.diffuse * diffuse) + style.specular * specular);
      }
      const double alpha =
          style.centralTransparency ? smoothstep(style.transparencyRadius - style.transparencyBand, style.transparencyRadius + style.transparencyBand, r) : 1.0;
      for (std::size_t k = 0; k < 3; ++k) px[k] = static_cast<float>(c[k] * alpha);
      px[3] = static_cast<float>(alpha);
    }
  return map;
}

const std::vector<lwv::Image>& SphereMapCache::maps(const std::vector<LitSphereStyle>& styles, const lwv::Vec3& light, std::uint32_t size) {
  if (light != light_ || size != size_) made_.clear();  // a new light re-lights every style
  light_ = light, size_ = size;
  current_.clear();
  for (const auto& s : styles) {
    auto it = std::find_if(made_.begin(), made_.end(), [&](const auto& m) { return m.first == s; });
    if (it == made_.end()) {
      made_.emplace_back(s, generateSphereMap(s, light, size));
      ++generated_;
      it = std::prev(made_.end());
    }
    current_.push_back(it->second);
  }
  return current_;
}

}  // namespace lwv::kernel
