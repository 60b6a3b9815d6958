// Bad input from a user (a file, a bundle, a session, a stroke, a plugin): one message that names
// the thing and the reason. The CLI prints it on one line and exits 1.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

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

/// `text` safe to print as one line on a terminal: control characters (a newline, ESC starting a
/// terminal escape sequence from a crafted header, the C1 controls U+0080–U+009F) become \xNN.
/// Error messages quote what files contain, so every message passes through this before printing.
inline std::string printableLine(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char c) { out += {'\\', 'x', kHex[c >> 4], kHex[c & 15]}; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7F) escape(c);
    else if (c1) escape(static_cast<unsigned char>(text[++i]));
    else out += static_cast<char>(c);
  }
  return out;
}

}  // namespace lwv::kernel
