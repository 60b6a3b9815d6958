// lwv-studio [FILE] [--open FILE] [--spacing SX SY SZ] [--load-session S.json] [--screenshot OUT.png]
//            [--bench-latency] [--size WxH] [--renderer NAME] [--mode navigate|paint|sketch|annotate|split]
//            [--no-recover]
// With --bench-latency (offscreen unless a platform is named) the editor's latencies are measured
// on the opened file and printed as one JSON document (bench/latency_bench.hpp); exit 0.
// With --screenshot the window is rendered (offscreen works: QT_QPA_PLATFORM=offscreen) to a PNG
// once the file is open and the session applied, and the program exits: 0, or 1 with one line on
// stderr naming what failed.
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTimer>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <cstdio>
#include <cstring>

#include "core/common/input_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/raw_name.hpp"
#include "core/memory/large_allocations.hpp"
#include "render/plugins/plugin_host.hpp"
#include "bench/latency_bench.hpp"
#include "ui/main_window.hpp"
#include "ui/tool_palette.hpp"

namespace {

constexpr int kMaxWindowSide = 8192;  ///< pixels: the frame stays under 256 MiB

void dropQtNotes(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtCriticalMsg || type == QtFatalMsg) std::fprintf(stderr, "lwv-studio: %s\n", message.toLocal8Bit().constData());
}

int fail(const QString& message) {
  std::fprintf(stderr, "lwv-studio: %s\n", lwv::kernel::printableLine(message.toLocal8Bit().toStdString()).c_str());
  return 1;
}

// --spacing SX SY SZ, as lwv takes it: three values, which Qt's parser (one value per option)
// cannot take, so they are taken out of argv before it runs. Exit 2 (usage) when malformed.
struct SpacingArgument {
  std::optional<std::array<double, 3>> spacing;
  std::string error;
};

SpacingArgument takeSpacing(int& argc, char** argv) {
  SpacingArgument out;
  for (int i = 1; i < argc;) {
    if (std::strncmp(argv[i], "--spacing=", 10) == 0) {
      out.error = "--spacing takes three values: --spacing SX SY SZ";
      return out;
    }
    if (std::strcmp(argv[i], "--spacing") != 0) {
      ++i;
      continue;
    }
    if (out.spacing) {
      out.error = "--spacing is given twice";
      return out;
    }
    if (i + 3 >= argc) {
      out.error = "--spacing needs three numbers: SX SY SZ";
      return out;
    }
    std::array<double, 3> s{};
    for (int k = 0; k < 3; ++k) {
      const char* text = argv[i + 1 + k];
      char* end = nullptr;
      const double v = std::strtod(text, &end);
      if (end == text || *end != '\0' || !std::isfinite(v) || !(v > 0) || v > 1e6) {
        out.error = std::string("--spacing: '") + text + "' is not a finite number in (0, 1e6]";
        return out;
      }
      s[static_cast<std::size_t>(k)] = v;
    }
    out.spacing = s;
    for (int j = i; j + 4 <= argc; ++j) argv[j] = argv[j + 4];  // argv[argc] (null) moves down too
    argc -= 4;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  // As in the lwv CLI, volume-sized arrays go back to the system when freed, and into huge pages
  // when allocated; frame-sized buffers stay in the heap for the next frame
  // (memory/large_allocations.hpp).
  lwv::kernel::memory::configureLargeAllocations(lwv::kernel::memory::AllocationProfile::Interactive);
  // With --screenshot the studio is a batch command: its stderr is one line on failure, as the
  // CLI's is, so Qt's own notes (XDG_RUNTIME_DIR, the offscreen platform's limits) are dropped.
  const auto given = [&](const char* option) {
    return std::any_of(argv + 1, argv + argc, [option](const char* a) { return std::strcmp(a, option) == 0; });
  };
  if (given("--screenshot") || given("--bench-latency")) qInstallMessageHandler(dropQtNotes);
  if (given("--bench-latency") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  const SpacingArgument spacing = takeSpacing(argc, argv);
  if (!spacing.error.empty()) {
    std::fprintf(stderr, "lwv-studio: %s\n", lwv::kernel::printableLine(spacing.error).c_str());
    return 2;
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName("lwv-studio");
  QApplication::setOrganizationName("lwv");
  QCommandLineParser parser;
  parser.setApplicationDescription("Local WYSIWYG volume visualization: paint and sketch on the rendered volume");
  parser.addHelpOption();
  parser.addPositionalArgument("FILE",
                               "a volume (raw, NRRD, NIfTI, MetaImage, VTK image data, a DICOM file or folder) or a bundle (.lwv)",
                               "[FILE]");
  const QCommandLineOption open("open", "Open FILE at start.", "FILE");
  // (Not --session: QApplication takes -session/--session for desktop session management.)
  const QCommandLineOption session("load-session", "Replay this session after opening.", "S.json");
  const QCommandLineOption screenshot("screenshot", "Render the window to OUT.png and exit.", "OUT.png");
  const QCommandLineOption size("size", "Window size (default 1280x800).", "WxH");
  const QCommandLineOption renderer("renderer", "Renderer plugin to start with (default: cuda if it runs, else cpu).", "NAME");
  const QCommandLineOption mode("mode", "Start in this mode: navigate, paint, sketch, annotate or split.", "MODE");
  const QCommandLineOption noRecover("no-recover", "Do not offer autosaved work back.");
  const QCommandLineOption benchLatency("bench-latency",
                                        "Measure the editor's latencies on FILE (a camera orbit, a paint stroke), print them as JSON and exit.");
  // (Taken out of argv before this parser runs: it takes three values. Listed for --help.)
  const QCommandLineOption spacingHelp("spacing", "Voxel spacing SX SY SZ, three values (overrides the file's).", "SX SY SZ");
  parser.addOptions({open, session, screenshot, size, renderer, mode, noRecover, spacingHelp, benchLatency});
  parser.process(app);
  if (parser.isSet(spacingHelp)) {  // a form takeSpacing does not take (it took every "--spacing SX SY SZ")
    std::fprintf(stderr, "lwv-studio: --spacing takes three values: --spacing SX SY SZ\n");
    return 2;
  }

  QString file = parser.value(open);
  if (file.isEmpty() && !parser.positionalArguments().isEmpty()) file = parser.positionalArguments().front();
  const bool bench = parser.isSet(benchLatency);
  const bool batch = parser.isSet(screenshot) || bench;
  if (batch && file.isEmpty()) return fail(bench ? "--bench-latency needs a file to open" : "--screenshot needs a file to open");

  lwv::kernel::PluginHost host;
  host.loadFrom(lwv::kernel::defaultPluginFolders());
  lwv::studio::MainWindow window(host);
  window.setOfferRecovery(!batch && !parser.isSet(noRecover));
  window.setPreferredRenderer(parser.value(renderer));
  window.setSpacingOverride(spacing.spacing);
  if (parser.isSet(size)) {
    // Bounded above too: a window of 100000x100000 asks for a 40 GB frame and crashed the studio.
    const QStringList wh = parser.value(size).split('x');
    bool okW = false, okH = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0, h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 200 || h < 150 || w > kMaxWindowSide || h > kMaxWindowSide)
      return fail("--size must be WxH, from 200x150 to " + QString::number(kMaxWindowSide) + "x" + QString::number(kMaxWindowSide));
    window.resize(w, h);
  }
  if (parser.isSet(mode)) {
    const auto m = lwv::studio::editModeNamed(parser.value(mode));
    if (!m) return fail("--mode must be navigate, paint, sketch, annotate or split");
    window.setMode(*m);
  }
  window.show();

  if (!file.isEmpty()) {
    std::optional<lwv::kernel::VolumeReadOptions> raw;
    const auto named = lwv::kernel::parseRawName(QFileInfo(file).fileName().toStdString());
    if (named.dims && named.type) raw = lwv::kernel::VolumeReadOptions{};  // the name says it all: no dialog (spacing: --spacing)
    else if (batch && QFileInfo(file).isDir()) raw = lwv::kernel::VolumeReadOptions{};  // as lwv does: the largest series
    else if (batch && lwv::studio::isRawFile(file)) return fail(file + ": the name gives no grid and type (e.g. name_64x64x64_uint8.raw)");
    window.openFile(file, raw);
    if (batch || parser.isSet(session)) {
      if (!window.waitForLoad()) {  // the error names the file already, as an InputError does: not twice
        const QString error = window.lastError();
        return fail(error.contains(QFileInfo(file).fileName()) ? error : file + ": " + error);
      }
      if (parser.isSet(session)) {
        try {
          window.document().loadSession(parser.value(session));
        } catch (const std::exception& e) {
          if (batch) return fail(QString::fromStdString(e.what()));
        }
      }
    }
  }
  if (bench) {
    const lwv::studio::LatencyFigures figures = lwv::studio::measureLatency(window);
    std::printf("%s\n", figures.json().c_str());
    window.document().discardAutosave();
    return 0;
  }
  if (batch) {
    QApplication::processEvents();
    window.renderView()->refine();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!window.grab().toImage().save(&buffer, "PNG")) return fail(parser.value(screenshot) + ": cannot encode the screenshot");
    try {  // through the one writer of every output (io/atomic_file.hpp): devices and links followed
      lwv::kernel::writeOutputFile(parser.value(screenshot).toStdString(), {png.constData(), static_cast<std::size_t>(png.size())});
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()));
    }
    window.document().discardAutosave();
    return 0;
  }
  return app.exec();
}
