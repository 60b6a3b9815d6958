// CLI11 validators over the kernel's one table of number ranges (common/number_ranges.hpp), so that
// an option and the session or bundle field it corresponds to accept the same numbers. CLI11's
// own Range and PositiveNumber accept NaN (every comparison with it is false); these do not.
#pragma once

#include <CLI/CLI.hpp>

#include "core/common/number_ranges.hpp"

namespace lwv::cli {

/// Accepts a finite number in `range` (for a list option, each of its values). A bad value is a
/// usage error (exit 2) naming the option.
inline CLI::Validator within(const kernel::NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        return range.contains(v) ? std::string() : "must be " + range.describe() + ", not " + text;
      },
      "finite in [" + CLI::detail::to_string(range.lo) + ", " + CLI::detail::to_string(range.hi) + "]");
}

}  // namespace lwv::cli
