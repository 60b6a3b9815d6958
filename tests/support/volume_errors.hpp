// The one-line reason readVolume refuses a file with, for the tests of bad input.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/common/input_error.hpp"
#include "core/io/volume_reader.hpp"

namespace lwv::test {

/// The message readVolume throws for `p` ("" if it reads).
inline std::string errorOf(const std::filesystem::path& p, const kernel::VolumeReadOptions& o = {}) {
  try {
    kernel::readVolume(p, o);
  } catch (const kernel::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace lwv::test

/// Expects the message `call` gives to contain `text` (and prints it where it does not).
#define EXPECT_ERROR_CONTAINS(call, text)                        \
  do {                                                           \
    const std::string message = (call);                          \
    EXPECT_NE(message.find(text), std::string::npos) << message; \
  } while (0)
