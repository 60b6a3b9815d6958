// lwv style --out S.png [--size N] [--color R,G,B] [--texture IMG] [--light X,Y,Z] [--ambient A]
//           [--diffuse D] [--specular S] [--shininess N] [--contour R,G,B,WIDTH]
//           [--central-transparency RADIUS,BAND]
// Writes the lit sphere map of a style as an RGBA PNG (transparent outside the disc; the light in
// eye space: +x right, +y up, +z toward the viewer; WIDTH, RADIUS, BAND fractions of the radius).
#include "commands/command.hpp"
#include "core/common/input_error.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/atomic_file.hpp"
#include "render/styles/lit_sphere.hpp"

namespace lwv::cli {

Command addStyleCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("style", "Generate a lit-sphere style map (PNG) from a colour or texture and the shared light");
  struct Options {
    std::string out, texture;
    std::uint32_t size = 128;
    std::vector<double> color{0.9, 0.85, 0.75}, light, contour, central;
    kernel::LitSphereStyle style;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("-o,--out", o->out, "PNG to write")->required();
  cmd->add_option("--size", o->size, "Width and height in pixels")->check(CLI::Range(8u, 4096u));
  cmd->add_option("--color", o->color, "Base colour R,G,B in [0,1]")->delimiter(',')->expected(3);
  cmd->add_option("--texture", o->texture, "A PNG whose colours replace the base colour (mapped over the disc)");
  cmd->add_option("--light", o->light, "Light direction X,Y,Z in eye space (default: upper left, in front)")->delimiter(',')->expected(3);
  cmd->add_option("--ambient", o->style.ambient, "Ambient coefficient")->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--diffuse", o->style.diffuse, "Diffuse coefficient")->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--specular", o->style.specular, "Specular coefficient")->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--shininess", o->style.shininess, "Specular exponent")->check(CLI::Range(1.0, 1024.0));
  cmd->add_option("--contour", o->contour, "Contour highlighting: R,G,B,WIDTH")->delimiter(',')->expected(4);
  cmd->add_option("--central-transparency", o->central, "Central transparency: RADIUS,BAND")->delimiter(',')->expected(2);
  return {cmd, [o] {
    kernel::refuseOutputOverInput(o->out, {o->texture});
    kernel::LitSphereStyle s = o->style;
    for (int k = 0; k < 3; ++k) s.color[static_cast<std::size_t>(k)] = static_cast<float>(o->color[static_cast<std::size_t>(k)]);
    s.texture = o->texture;
    if (!o->contour.empty()) {
      s.contour = true;
      for (int k = 0; k < 3; ++k) s.contourColor[static_cast<std::size_t>(k)] = static_cast<float>(o->contour[static_cast<std::size_t>(k)]);
      s.contourWidth = o->contour[3];
    }
    if (!o->central.empty()) {
      s.centralTransparency = true;
      s.transparencyRadius = o->central[0], s.transparencyBand = o->central[1];
    }
    kernel::checkStyle(s, "lwv style");
    const lwv::Vec3 light = o->light.empty() ? kernel::defaultStyleLight() : lwv::Vec3{o->light[0], o->light[1], o->light[2]};
    kernel::writePng(kernel::generateSphereMap(s, kernel::checkedLight(light, "--light"), o->size), o->out);
    return 0;
  }};
}

}  // namespace lwv::cli
