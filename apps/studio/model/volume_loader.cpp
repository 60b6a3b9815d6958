#include "model/volume_loader.hpp"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <cctype>
#include <filesystem>
#include <system_error>

#include "core/common/input_error.hpp"
#include "core/io/volume_format.hpp"

namespace lwv::studio {

namespace {

struct Cancelled {};

bool sameParameters(const kernel::topology::SimplifyParams& a, const kernel::topology::SimplifyParams& b) {
  return a == b;
}

// Runs `f` on the loader's thread (queued), unless the loader is gone by then.
template <typename F>
void post(VolumeLoader* loader, F&& f) {
  QMetaObject::invokeMethod(loader, std::forward<F>(f), Qt::QueuedConnection);
}

}  // namespace

bool isBundleFile(const QString& path) { return path.endsWith(".lwv", Qt::CaseInsensitive); }

bool isRawFile(const QString& path) {
  const std::filesystem::path file = path.toStdString();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))  // not there (yet): by its name
    return path.endsWith(".raw", Qt::CaseInsensitive) || path.endsWith(".raw.gz", Qt::CaseInsensitive);
  try {
    return kernel::detectVolumeFormat(file, path.toStdString()) == kernel::VolumeFormat::Raw;
  } catch (const kernel::InputError&) {
    return false;  // a format lwv does not read: the loader says which
  }
}

namespace {

/// A SeriesInstanceUID as part of a file name: a UID is digits and dots, but one read from a
/// hostile file may hold anything ("../../x"), so all else becomes '_'.
QString fileNamePart(const std::string& uid) {
  QString out;
  for (const char c : uid) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? QChar(c) : QChar('_');
  return out;
}

}  // namespace

QString cachedBundlePath(const QString& volumePath, const kernel::topology::SimplifyParams& simplify,
                         const std::optional<std::string>& series, const kernel::VolumeReadOptions& read) {
  const QFileInfo volume(volumePath);
  QString given;
  if (read.dims) given += QString("-grid-%1x%2x%3").arg((*read.dims)[0]).arg((*read.dims)[1]).arg((*read.dims)[2]);
  if (read.type) given += QString("-") + lwv::toString(*read.type);
  if (read.bigEndian) given += "-be";
  if (read.spacing)
    given += QString("-spacing-%1-%2-%3").arg((*read.spacing)[0], 0, 'g', 17).arg((*read.spacing)[1], 0, 'g', 17).arg((*read.spacing)[2], 0, 'g', 17);
  const QString name = volume.fileName() + (series ? "-series-" + fileNamePart(*series) : QString()) + given +
                       (simplify == kernel::topology::SimplifyParams{}
                            ? QString()
                            : QString("-b%1-%2").arg(simplify.branches).arg(kernel::topology::toString(simplify.measure))) +
                       ".lwv";
  if (QFileInfo(volume.absolutePath()).isWritable() && qEnvironmentVariableIsEmpty("LWV_STUDIO_CACHE_DIR"))
    return volume.absolutePath() + "/" + name;
  const QString folder = !qEnvironmentVariableIsEmpty("LWV_STUDIO_CACHE_DIR")
                             ? qEnvironmentVariable("LWV_STUDIO_CACHE_DIR")
                             : QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  return folder + "/" + name;
}

VolumeLoader::VolumeLoader(QObject* parent) : QObject(parent) {}

VolumeLoader::~VolumeLoader() {
  cancel();
  join();
}

void VolumeLoader::cancel() { cancel_ = true; }

void VolumeLoader::join() {
  if (worker_.joinable()) worker_.join();
}

void VolumeLoader::start(const LoadRequest& request) {
  cancel();
  join();
  cancel_ = false;
  running_ = true;
  try {
    startWorker(request);
  } catch (const std::system_error& e) {  // the system refused the thread: say so, never abort
    running_ = false;
    const QString message = request.path + ": cannot start the background loading (" + QString::fromStdString(e.what()) + ")";
    post(this, [this, message] { emit failed(message); });
  }
}

void VolumeLoader::startWorker(const LoadRequest& request) {
  worker_ = std::thread([this, request] {
    const std::string path = request.path.toStdString();
    auto finish = [this](auto&& signal) {
      post(this, [this, signal] {
        running_ = false;
        signal();
      });
    };
    try {
      if (isBundleFile(request.path)) {
        post(this, [this] { emit progress("reading the bundle", 0.0); });
        auto bundle = std::make_shared<const kernel::Bundle>(kernel::readBundle(path));
        finish([this, bundle, request] { emit loaded(bundle, request.path, false); });
        return;
      }
      const QString cache = cachedBundlePath(request.path, request.simplify, request.options.series, request.options);
      const QFileInfo cacheInfo(cache), volumeInfo(request.path);
      if (cacheInfo.exists() && cacheInfo.lastModified() >= volumeInfo.lastModified()) {
        try {
          auto cached = std::make_shared<const kernel::Bundle>(kernel::readBundle(cache.toStdString()));
          if (cached->source == volumeInfo.fileName().toStdString() && sameParameters(cached->params, request.simplify) &&
              (!request.options.spacing || cached->volume.spacing == *request.options.spacing)) {
            finish([this, cached, cache] { emit loaded(cached, cache, true); });
            return;
          }
        } catch (const kernel::InputError&) {
          // A stale or damaged cache: preprocess again and replace it.
        }
      }
      post(this, [this] { emit progress("reading the volume", 0.0); });
      kernel::Volume volume = kernel::readVolume(path, request.options);
      if (cancel_) throw Cancelled{};
      auto bundle = std::make_shared<const kernel::Bundle>(kernel::makeBundle(
          std::move(volume), volumeInfo.fileName().toStdString(), request.simplify, [this](const std::string& stage, double fraction) {
            if (cancel_) throw Cancelled{};  // between stages: the topology code runs to the next one
            post(this, [this, stage, fraction] { emit progress(QString::fromStdString(stage), fraction); });
          }));
      if (cancel_) throw Cancelled{};
      QString where = cache;
      try {
        QDir().mkpath(QFileInfo(cache).absolutePath());
        kernel::writeBundle(*bundle, cache.toStdString());
      } catch (const kernel::InputError&) {
        where = request.path + ".lwv";  // not cached (read-only place): opened all the same
      }
      finish([this, bundle, where] { emit loaded(bundle, where, false); });
    } catch (const Cancelled&) {
      finish([this] { emit cancelled(); });
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      finish([this, message] { emit failed(message); });
    }
  });
}

}  // namespace lwv::studio
