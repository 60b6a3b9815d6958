#include "dicom_transcode.hpp"

#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>

namespace lwv::test {

namespace {

gdcm::TransferSyntax syntaxOf(DicomCompression c) {
  switch (c) {
    case DicomCompression::JpegLossless: return gdcm::TransferSyntax::JPEGLosslessProcess14_1;
    case DicomCompression::Jpeg2000Lossless: return gdcm::TransferSyntax::JPEG2000Lossless;
    case DicomCompression::JpegLsLossless: return gdcm::TransferSyntax::JPEGLSLossless;
    case DicomCompression::Rle: return gdcm::TransferSyntax::RLELossless;
  }
  return gdcm::TransferSyntax::RLELossless;
}

}  // namespace

std::string transferSyntaxUid(DicomCompression c) {
  return gdcm::TransferSyntax::GetTSString(syntaxOf(c));
}

const char* toString(DicomCompression c) {
  switch (c) {
    case DicomCompression::JpegLossless: return "JPEG lossless";
    case DicomCompression::Jpeg2000Lossless: return "JPEG 2000 lossless";
    case DicomCompression::JpegLsLossless: return "JPEG-LS lossless";
    case DicomCompression::Rle: return "RLE lossless";
  }
  return "?";
}

std::string transcodeDicom(const std::filesystem::path& in, const std::filesystem::path& out, DicomCompression c) {
  gdcm::ImageReader reader;
  reader.SetFileName(in.c_str());
  if (!reader.Read()) return "GDCM cannot read " + in.string();
  gdcm::ImageChangeTransferSyntax change;
  change.SetTransferSyntax(syntaxOf(c));
  change.SetInput(reader.GetImage());
  if (!change.Change()) return std::string("GDCM cannot encode ") + toString(c);
  gdcm::ImageWriter writer;
  writer.SetFileName(out.c_str());
  writer.SetFile(reader.GetFile());
  writer.SetImage(change.GetOutput());
  if (!writer.Write()) return "GDCM cannot write " + out.string();
  return "";
}

}  // namespace lwv::test
