// The kernel's logger (spdlog, stderr). One place so the CLI can set the level once.
#pragma once

#include <memory>

#include <spdlog/logger.h>

namespace lwv::kernel {

std::shared_ptr<spdlog::logger> logger();

}  // namespace lwv::kernel
