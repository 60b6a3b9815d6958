// Bad input from a user (a file, a bundle, a session, a stroke, a plugin): one message that names
// the thing and the reason. The CLI prints it on one line and exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace lwv::kernel {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& what, const std::string& reason)
      : std::runtime_error(what + ": " + reason), subject_(what), reason_(reason) {}
  /// The thing named, and the reason alone (for re-wrapping under a larger subject).
  const std::string& subject() const { return subject_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string subject_, reason_;
};

}  // namespace lwv::kernel
