// Re-encodes a DICOM file in another transfer syntax with GDCM's own encoders (the library the
// reader decodes with; the encoders are separate code paths from the decoders it is tested on).
// Kept out of formats_test.cpp so that GDCM's headers are compiled in this one file.
#pragma once

#include <filesystem>
#include <string>

namespace lwv::test {

enum class DicomCompression { JpegLossless, Jpeg2000Lossless, JpegLsLossless, Rle };

/// The transfer syntax UID of `c`, as it appears in the file meta header.
std::string transferSyntaxUid(DicomCompression c);
const char* toString(DicomCompression c);

/// Writes `in` to `out` with its pixel data encoded as `c`; returns "" or why it failed.
std::string transcodeDicom(const std::filesystem::path& in, const std::filesystem::path& out, DicomCompression c);

}  // namespace lwv::test
