#include "editing/table_dump.hpp"

#include <cstdio>

namespace lwv::kernel {

std::string dumpTables(const lwv::TransferFunctionTable& t, const TransferFunction2DSpec& widgets) {
  std::string out = dumpTables(t);
  if (widgets.function.empty()) return out;
  out.resize(out.size() - 2);  // "}\n"
  return out + ",\"widgets2d\":" + transferFunction2DJson(widgets).dump() + "}\n";
}

std::string dumpTables(const lwv::TransferFunctionTable& t) {
  std::string out = "{\"bins\":" + std::to_string(t.bins()) + ",\"branches\":[\n";
  char buf[256];
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto& s = t.style(r);
    std::snprintf(buf, sizeof buf, "{\"id\":%zu,\"style\":{\"brightness\":%.6g,\"silhouette\":%.6g,\"hidden\":%s,\"ghost\":%.6g},",
                  r, s.brightness, s.silhouette, s.hidden ? "true" : "false", s.ghost);
    out += buf;
    out += "\"rgba\":[";
    for (std::size_t b = 0; b < t.bins(); ++b) {
      const auto& e = t.at(r, b);
      std::snprintf(buf, sizeof buf, "%s[%.6g,%.6g,%.6g,%.6g]", b ? "," : "", e.r, e.g, e.b, e.a);
      out += buf;
    }
    out += r + 1 < t.rows() ? "]},\n" : "]}\n";
  }
  return out + "]}\n";
}

}  // namespace lwv::kernel
