// lwv info VOLUME [volume flags] [--json]
// A DICOM folder (or file) lists its series too: UID, description, grid, and why one cannot be
// read; the volume shown is the one --series names, else the largest.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/command.hpp"
#include "commands/volume_options.hpp"
#include "core/io/dicom/dicom_series.hpp"
#include "core/io/volume_format.hpp"
#include "core/volume/patient_axes.hpp"

namespace lwv::cli {

namespace {

nlohmann::json seriesJson(const kernel::dicom::DicomSeries& s) {
  return {{"uid", s.uid},
          {"description", s.description},
          {"modality", s.modality},
          {"dims", s.dims},
          {"spacing", s.spacing},
          {"files", s.files.size()},
          {"problem", s.problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.problem)}};
}

void printSeries(const kernel::dicom::DicomFolder& folder, const std::string& chosen) {
  std::cout << "  series    " << folder.series.size() << " (" << folder.skippedFiles << " other files skipped";
  if (folder.malformedFiles > 0) std::cout << ", " << folder.malformedFiles << " of them malformed";
  std::cout << ")\n";
  for (const auto& s : folder.series) {
    std::cout << "    " << (s.uid == chosen ? "* " : "  ") << s.uid << "  \"" << s.description << "\"  " << s.modality
              << "  " << s.dims[0] << " x " << s.dims[1] << " x " << s.dims[2];
    if (!s.problem.empty()) std::cout << "  (cannot be read: " << s.problem << ")";
    std::cout << "\n";
  }
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a volume's grid, type, spacing and value range (a DICOM folder's series too)");
  auto options = std::make_shared<VolumeOptions>();
  auto json = std::make_shared<bool>(false);
  options->addTo(*cmd);
  cmd->add_flag("--json", *json, "One JSON document on stdout");
  return {cmd, [options, json] {
    std::optional<kernel::dicom::DicomFolder> dicomFolder;
    if (std::filesystem::exists(options->path) &&
        kernel::detectVolumeFormat(options->path, options->path) == kernel::VolumeFormat::Dicom)
      dicomFolder = kernel::dicom::scanDicom(options->path, options->path);
    const kernel::Volume v = options->read();
    std::string chosen;
    if (dicomFolder) {
      const std::optional<std::string> uid = options->series.empty() ? std::nullopt : std::optional(options->series);
      chosen = kernel::dicom::chooseSeries(*dicomFolder, uid, options->path).uid;
    }
    if (*json) {
      nlohmann::json out{{"dims", v.dims},
                         {"type", lwv::toString(v.type)},
                         {"spacing", v.spacing},
                         {"range", {v.minValue, v.maxValue}},
                         {"nonfinite", v.nonFinite}};
      // Where the grid lies: the first voxel's centre and each index axis' unit direction (LPS
      // patient space where the file gave one: "orientation" is then its code, e.g. "LPS").
      const auto& o = v.orientation;
      out["origin"] = o.origin;
      out["direction"] = {o.axis(0), o.axis(1), o.axis(2)};
      out["orientation"] = o.patient ? nlohmann::json(kernel::orientationCode(o)) : nlohmann::json(nullptr);
      if (dicomFolder) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& s : dicomFolder->series) list.push_back(seriesJson(s));
        out["series"] = list;
        out["series_read"] = chosen;
        out["skipped_files"] = dicomFolder->skippedFiles;
        out["malformed_files"] = dicomFolder->malformedFiles;
      }
      std::cout << out.dump() << "\n";
    } else {
      std::cout << options->path << "\n";
      if (dicomFolder) printSeries(*dicomFolder, chosen);
      std::cout << "  dims      " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2] << "\n"
                << "  type      " << lwv::toString(v.type) << "\n"
                << "  spacing   " << v.spacing[0] << " " << v.spacing[1] << " " << v.spacing[2] << "\n"
                << "  range     " << v.minValue << " .. " << v.maxValue << "\n"
                << "  nonfinite " << v.nonFinite << "\n";
      const auto& o = v.orientation;
      std::cout << "  origin    " << o.origin[0] << " " << o.origin[1] << " " << o.origin[2] << "\n"
                << "  axes      ";
      for (int a = 0; a < 3; ++a) {
        const auto d = o.axis(a);
        std::cout << (a ? "  " : "") << "(" << d[0] << " " << d[1] << " " << d[2] << ")";
      }
      std::cout << "\n  patient   " << (o.patient ? kernel::orientationCode(o) + " (index axes towards)" : "unknown")
                << "\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
