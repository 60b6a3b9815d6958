// lwv bricks BUNDLE -o FOLDER [--brick N]: a bundle cut into bricks as a distributed engine
// returns its result (issue 28 item 4, bundle/assembled_bundle.hpp): the tree once and each
// brick's voxels, segments and labels; every command reads the folder as the bundle itself.
#include <iostream>

#include "bundle/assembled_bundle.hpp"
#include "bundle/bundle.hpp"
#include "commands/command.hpp"

namespace lwv::cli {

Command addBricksCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bricks", "Cut a bundle into bricks, as a distributed engine hands them over (an assembled bundle)");
  struct Options {
    std::string bundle, out;
    std::uint32_t brick = 64;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess (or an assembled one)")->required();
  cmd->add_option("-o,--out", o->out, "The new folder of the assembled bundle")->required();
  cmd->add_option("--brick", o->brick, "Brick edge in voxels")->check(CLI::Range(8u, 1024u));
  return {cmd, [o] {
    const kernel::Bundle bundle = kernel::readBundle(o->bundle);
    kernel::writeAssembledBundle(bundle, o->out, o->brick);
    std::uint64_t bricks = 1;
    for (auto d : bundle.volume.dims) bricks *= (d + o->brick - 1) / o->brick;
    std::cout << o->out << ": " << bricks << " bricks of " << o->brick << "³ voxels, " << bundle.branches.size() << " branches\n";
    return 0;
  }};
}

}  // namespace lwv::cli
