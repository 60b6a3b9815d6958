// Opening a file in the studio: a bundle is read; a volume is preprocessed in a worker thread
// (progress per stage, cancellable between stages) and its bundle cached — beside the volume when
// that folder is writable, else in the cache folder — and reused next time while it is newer than
// the volume and made with the same parameters.
#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "bundle/bundle.hpp"
#include "core/io/volume_reader.hpp"

namespace lwv::studio {

struct LoadRequest {
  QString path;                        ///< a bundle (.lwv) or a volume
  kernel::VolumeReadOptions options;   ///< raw: dims, type, byte order (from the dialog)
  kernel::topology::SimplifyParams simplify;
};

bool isBundleFile(const QString& path);
/// A file lwv reads as headerless raw (.raw, .raw.gz, or a name of no format lwv knows): the
/// studio asks for its dims and type. A format lwv names but does not read (.tif, .vtk, …) is
/// not raw: opening it says "unsupported format" rather than asking for a grid.
bool isRawFile(const QString& path);

/// The cached bundle's path for a volume: <volume>.lwv beside it when the folder is writable,
/// else in $LWV_STUDIO_CACHE_DIR or the platform cache folder. A DICOM series chosen among
/// several of a folder has its own (<folder>-series-<UID>.lwv), and so does a volume read with a
/// spacing, grid or type the user gave (lwv-studio --spacing, the raw dialog): a bundle made one
/// way is never reused for another.
QString cachedBundlePath(const QString& volumePath, const kernel::topology::SimplifyParams& simplify,
                         const std::optional<std::string>& series = std::nullopt, const kernel::VolumeReadOptions& read = {});

class VolumeLoader : public QObject {
  Q_OBJECT

 public:
  explicit VolumeLoader(QObject* parent = nullptr);
  ~VolumeLoader() override;  ///< cancels and joins a running load

  /// Starts loading; a load already running is cancelled first. Results arrive as signals on
  /// this object's thread.
  void start(const LoadRequest& request);
  void cancel();
  bool running() const { return running_; }

 signals:
  void progress(const QString& stage, double fraction);
  void loaded(std::shared_ptr<const lwv::kernel::Bundle> bundle, const QString& bundlePath, bool fromCache);
  void failed(const QString& message);
  void cancelled();

 private:
  void join();
  void startWorker(const LoadRequest& request);
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
};

}  // namespace lwv::studio
