// The design gallery in the studio: six candidate transfer functions from the histogram's peaks
// (by default each revealing one material, the background transparent: gallery/reveal.hpp),
// rendered progressively as thumbnails in the current view; a click on one iterates (six heights
// of the next bump of the chosen candidate); Apply gives every unlocked branch the chosen one
// (a "set-tf" operation: undoable, recorded in the session). The method switch starts again
// from the first iteration of the other method. Candidates and thumbnails are made on a worker
// with the dialog's own renderer (issue 27: the GUI thread never waits for them); a newer request
// (a switch, a click) cancels the frame in flight and drops what the older one still sends.
#pragma once

#include <QDialog>

#include <atomic>

#include <memory>
#include <vector>

#include "editing/gallery/design_gallery.hpp"
#include "editing/gallery/reveal.hpp"
#include "model/latest_job_worker.hpp"
#include "model/studio_document.hpp"

class QComboBox;
class QLabel;
class QToolButton;

namespace lwv::studio {

class GalleryDialog : public QDialog {
  Q_OBJECT

 public:
  /// `method`: reveal (each candidate one material, chosen for diverse images) or the VPT paper's.
  explicit GalleryDialog(StudioDocument& document, QWidget* parent = nullptr, kernel::GalleryMethod method = kernel::GalleryMethod::Reveal);
  ~GalleryDialog() override;
  /// The candidates are made and all their thumbnails shown (tests wait on it).
  bool ready() const;

  /// Starts again from the first iteration of `method` (as the dialog's method switch does).
  void setMethod(kernel::GalleryMethod method);
  kernel::GalleryMethod method() const { return method_; }
  QComboBox* methodBox() const { return methodBox_; }
  /// Refines candidate `index` (as a click does; the thumbnails follow from the worker).
  void choose(int index);
  /// Applies the last chosen candidate (else the first) to the document.
  void applyChosen();
  int iteration() const { return iteration_; }
  const std::vector<std::vector<kernel::GalleryBump>>& candidates() const { return candidates_; }
  QToolButton* button(int index) const { return buttons_[static_cast<std::size_t>(index)]; }

 private:
  struct Job {  // what a worker's job needs from the GUI thread, copied when it is posted
    std::uint64_t generation = 0;
    lwv::Camera camera;
    lwv::RenderSettings settings;
  };
  Job newJob();
  void showPending();
  void renderThumbnails(const Job& job, const std::vector<std::vector<kernel::GalleryBump>>& candidates);
  void startWith(kernel::GalleryMethod method);

  StudioDocument& document_;
  std::unique_ptr<kernel::RendererSession> renderer_;
  std::vector<std::vector<kernel::GalleryBump>> candidates_;
  std::vector<kernel::GalleryBump> chosen_;
  std::vector<QToolButton*> buttons_;
  QLabel* caption_;
  QComboBox* methodBox_;
  kernel::GalleryMethod method_;
  int iteration_ = 0;
  std::size_t shown_ = 0;  // thumbnails of the current generation shown
  std::uint64_t generation_ = 0;
  std::atomic<bool> cancel_{false};
  std::unique_ptr<LatestJobWorker> worker_;  // last: its job uses the rest
};

}  // namespace lwv::studio
