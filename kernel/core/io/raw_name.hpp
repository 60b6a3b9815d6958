// Dims and type of a raw volume from its file name, e.g. "tooth_103x94x161_uint8.raw" or
// "engine_256x256x128_uint8.raw.gz": the tokens between '_' of the name (without .raw/.gz) are
// searched for one "XxYxZ" and one type name (uint8, uint16, int16, float32).
#pragma once

#include <optional>
#include <string_view>

#include <lwv/volume.hpp>

namespace lwv::kernel {

struct RawNameInfo {
  std::optional<lwv::Dims> dims;
  std::optional<lwv::ScalarType> type;
};

/// Never throws for any input: a token that looks like dims but does not fit 32 bits is ignored.
RawNameInfo parseRawName(std::string_view fileName);

/// "uint8" → UInt8, …; nullopt for anything else.
std::optional<lwv::ScalarType> parseScalarType(std::string_view name);

}  // namespace lwv::kernel
