// The design gallery in the studio: six candidate transfer functions from the histogram's peaks
// (by default each revealing one material, the background transparent: gallery/reveal.hpp),
// rendered progressively as thumbnails in the current view; a click on one iterates (six heights
// of the next bump of the chosen candidate); Apply gives every unlocked branch the chosen one
// (a "set-tf" operation: undoable, recorded in the session). The method switch starts again
// from the first iteration of the other method.
#pragma once

#include <QDialog>

#include <memory>
#include <vector>

#include "gallery/design_gallery.hpp"
#include "gallery/reveal.hpp"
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

  /// Starts again from the first iteration of `method` (as the dialog's method switch does).
  void setMethod(kernel::GalleryMethod method);
  kernel::GalleryMethod method() const { return method_; }
  QComboBox* methodBox() const { return methodBox_; }
  /// Refines candidate `index` (as a click does).
  void choose(int index);
  /// Applies the last chosen candidate (else the first) to the document.
  void applyChosen();
  int iteration() const { return iteration_; }
  const std::vector<std::vector<kernel::GalleryBump>>& candidates() const { return candidates_; }
  QToolButton* button(int index) const { return buttons_[static_cast<std::size_t>(index)]; }

 private:
  void renderThumbnails();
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
};

}  // namespace lwv::studio
