#include "core/common/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace lwv::kernel {

std::shared_ptr<spdlog::logger> logger() {
  static const std::shared_ptr<spdlog::logger> instance = [] {
    auto l = spdlog::stderr_color_mt("lwv");
    l->set_pattern("lwv: %l: %v");
    return l;
  }();
  return instance;
}

}  // namespace lwv::kernel
