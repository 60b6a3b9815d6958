// lwv SDK — the one exception type plugins throw.
//
// A plugin reports a failure of an interface call by throwing lwv::PluginError (or any
// std::exception). The kernel catches every exception at the plugin boundary and turns it into
// one message naming the plugin; nothing a plugin throws terminates the host.
#pragma once

#include <stdexcept>
#include <string>

namespace lwv {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lwv
