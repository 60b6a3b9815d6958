#include "core/common/number_ranges.hpp"

#include <cstdio>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

std::string shortest(double v) {  // 0.01, 1e+06, nan: as a user would type them
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

std::string NumberRange::describe() const { return "a finite number in [" + shortest(lo) + ", " + shortest(hi) + "]"; }

double checkedNumber(double v, const NumberRange& range, const std::string& what) {
  if (!range.contains(v)) throw InputError(what, std::string(range.name) + " must be " + range.describe() + ", not " + shortest(v));
  return v;
}

}  // namespace lwv::kernel
