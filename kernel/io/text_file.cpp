#include "io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "common/input_error.hpp"

namespace lwv::kernel {

std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace lwv::kernel
