// The NRRD header (http://teem.sourceforge.net/nrrd/format.html), as far as lwv reads it:
// 3-D scalar volumes of type uint8, uint16, int16 or float32, raw or gzip encoded, attached
// (.nrrd) or detached (.nhdr with "data file"), and the orientation of a patient space ("space:
// right-anterior-superior" and its kin, "space directions", "space origin") as Slicer writes it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <lwv/volume.hpp>

#include "core/volume/volume.hpp"

namespace lwv::kernel {

enum class NrrdEncoding { Raw, Gzip };

struct NrrdHeader {
  lwv::Dims dims{0, 0, 0};
  lwv::ScalarType type = lwv::ScalarType::UInt8;
  NrrdEncoding encoding = NrrdEncoding::Raw;
  bool bigEndian = false;
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  std::string dataFile;        ///< empty: data follows the header in the same file
  std::int64_t lineSkip = 0;
  std::int64_t byteSkip = 0;   ///< −1: the data are the last bytes of the file (raw only)
  std::size_t headerBytes = 0; ///< bytes up to and including the blank line
  bool terminated = false;     ///< a blank line ended the header (required before attached data)
  /// In LPS, as every reader gives it: from "space directions" (normalized) and "space origin"
  /// where "space" names a patient space (RAS, LAS, LPS, long or short); patient false otherwise
  /// (no space, "scanner-xyz", "3D-right-handed", or directions that are not orthogonal).
  Orientation orientation;
};

/// Parses the header at the start of `text` (the file's first bytes; the header ends at the
/// first empty line or at the end of `text` for a detached header). Throws InputError naming
/// `what` and the offending field; never crashes on any input.
NrrdHeader parseNrrdHeader(std::string_view text, const std::string& what);

}  // namespace lwv::kernel
