// Whole text files (JSON documents: transfer functions, widgets, sessions).
#pragma once

#include <filesystem>
#include <string>

namespace lwv::kernel {

/// The file's contents. Throws InputError naming the file if it cannot be opened.
std::string readTextFile(const std::filesystem::path& file);

}  // namespace lwv::kernel
