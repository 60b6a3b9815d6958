#include "core/volume/patient_axes.hpp"

#include <cmath>

namespace lwv::kernel {

std::string orientationCode(const Orientation& orientation) {
  if (!orientation.patient) return "";
  std::string code;
  for (int a = 0; a < 3; ++a) {
    const auto d = orientation.axis(a);
    int major = 0;
    for (int r = 1; r < 3; ++r)
      if (std::abs(d[r]) > std::abs(d[major])) major = r;
    static constexpr char kPositive[] = {'L', 'P', 'S'}, kNegative[] = {'R', 'A', 'I'};
    code += d[major] >= 0 ? kPositive[major] : kNegative[major];
  }
  return code;
}

}  // namespace lwv::kernel
