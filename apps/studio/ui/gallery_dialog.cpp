#include "ui/gallery_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/common/input_error.hpp"
#include "render/transfer_function_spec.hpp"
#include "ui/image_convert.hpp"

#include <algorithm>

namespace lwv::studio {

namespace {

constexpr int kThumbWidth = 240, kThumbHeight = 180;
constexpr double kStopRmse = 0.004;

}  // namespace

GalleryDialog::GalleryDialog(StudioDocument& document, QWidget* parent, kernel::GalleryMethod method)
    : QDialog(parent), document_(document), method_(method) {
  setWindowTitle(tr("Design gallery"));
  setObjectName("gallery");
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  methodBox_ = new QComboBox(this);
  methodBox_->addItem(tr("Reveal: one material each, chosen for diverse images"));  // (index = GalleryMethod)
  methodBox_->addItem(tr("VPT: the paper's six bumps, one lowered to 0.3 each"));
  methodBox_->setCurrentIndex(method == kernel::GalleryMethod::Reveal ? 0 : 1);
  methodBox_->setToolTip(tr("How the first six candidates are made; switching starts again"));
  top->addWidget(new QLabel(tr("Method:"), this));
  top->addWidget(methodBox_);
  top->addStretch();
  layout->addLayout(top);
  caption_ = new QLabel(this);
  layout->addWidget(caption_);
  auto* grid = new QGridLayout;
  for (int i = 0; i < 6; ++i) {
    auto* b = new QToolButton(this);
    b->setIconSize(QSize(kThumbWidth, kThumbHeight));
    b->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
    b->setToolTip(tr("Refine this one"));
    connect(b, &QToolButton::clicked, this, [this, i] { choose(i); });
    grid->addWidget(b, i / 3, i % 3);
    buttons_.push_back(b);
  }
  layout->addLayout(grid);
  auto* box = new QDialogButtonBox(this);
  QPushButton* apply = box->addButton(tr("Apply the chosen one"), QDialogButtonBox::AcceptRole);
  box->addButton(QDialogButtonBox::Close);
  connect(apply, &QPushButton::clicked, this, &GalleryDialog::applyChosen);
  connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(box);

  renderer_ = document_.makeRenderer();
  renderer_->setCancelFlag(&cancel_);  // (a superseded or closed gallery stops its frame)
  worker_ = std::make_unique<LatestJobWorker>();
  startWith(method);
  connect(methodBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
    setMethod(i == 0 ? kernel::GalleryMethod::Reveal : kernel::GalleryMethod::Vpt);
  });
}

GalleryDialog::~GalleryDialog() {
  cancel_ = true;
  worker_.reset();  // its job uses the renderer and posts to us
  renderer_->setCancelFlag(nullptr);
}

void GalleryDialog::setMethod(kernel::GalleryMethod method) {
  const QSignalBlocker quiet(methodBox_);
  methodBox_->setCurrentIndex(method == kernel::GalleryMethod::Reveal ? 0 : 1);
  if (method != method_) startWith(method);
}

// The first iteration is made on the worker (reveal renders a pool of previews to choose from:
// seconds on a CT), then its thumbnails; the dialog stays live and shows each as it comes.
void GalleryDialog::startWith(kernel::GalleryMethod method) {
  method_ = method;
  iteration_ = 0;
  chosen_.clear();
  candidates_.clear();
  const Job job = newJob();
  worker_->post([this, job, method, bundle = document_.sharedBundle()] {
    cancel_ = false;  // (raised by newJob for the job before this one)
    renderer_->setView(job.camera, {kThumbWidth, kThumbHeight}, job.settings);
    std::vector<std::vector<kernel::GalleryBump>> candidates;
    QString error;
    try {
      candidates = kernel::firstIteration(method, bundle->volume.view(), *renderer_).candidates;
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    if (cancel_) return;
    QMetaObject::invokeMethod(this, [this, job, candidates, error] {
      if (job.generation != generation_) return;
      if (!error.isEmpty()) caption_->setText(error);
      candidates_ = candidates;
      showPending();
    }, Qt::QueuedConnection);
    renderThumbnails(job, candidates);
  });
}

// (GUI thread.) A new generation: whatever the worker does for an older one is stopped and dropped.
GalleryDialog::Job GalleryDialog::newJob() {
  cancel_ = true;
  Job job;
  job.generation = ++generation_;
  job.camera = document_.camera();
  job.settings = document_.settings();
  shown_ = 0;
  showPending();
  return job;
}

void GalleryDialog::showPending() {
  const QString first = method_ == kernel::GalleryMethod::Reveal
                            ? tr("Six candidates, each showing something the others do not: click the best to refine it")
                            : tr("The paper's six candidates, each with one bump lowered to 0.3: click the best to refine it");
  if (candidates_.empty()) caption_->setText(tr("Making the candidates…"));
  else caption_->setText(iteration_ == 0 ? first
                                         : tr("Iteration %1: six heights of bump %2 of the chosen candidate").arg(iteration_).arg(
                                               (iteration_ - 1) % std::max<int>(1, static_cast<int>(chosen_.size())) + 1));
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    const bool pending = i >= shown_;
    buttons_[i]->setVisible(candidates_.empty() || i < candidates_.size());
    buttons_[i]->setEnabled(!pending);  // a click picks what it shows
    if (pending) buttons_[i]->setIcon(QIcon()), buttons_[i]->setText(tr("%1 · rendering…").arg(i + 1));
  }
}

// (The worker.) Each thumbnail coarse to fine, posted as soon as it is done.
void GalleryDialog::renderThumbnails(const Job& job, const std::vector<std::vector<kernel::GalleryBump>>& candidates) {
  renderer_->setView(job.camera, {kThumbWidth, kThumbHeight}, job.settings);
  for (std::size_t i = 0; i < candidates.size() && i < buttons_.size(); ++i) {
    if (cancel_) return;
    kernel::ProgressiveResult result;
    try {
      renderer_->setTables(kernel::tableFrom(kernel::specOf(candidates[i]), renderer_->branches().size()));  // (splits included)
      result = kernel::renderProgressively(*renderer_, kStopRmse);
    } catch (const std::exception& e) {
      const QString error = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(this, [this, job, error] {
        if (job.generation == generation_) caption_->setText(error);
      }, Qt::QueuedConnection);
      return;
    }
    if (cancel_) return;  // (a cancelled frame is empty)
    const QImage image = toQImage(result.image);
    QMetaObject::invokeMethod(this, [this, job, i, image, frames = result.frames] {
      if (job.generation != generation_) return;
      buttons_[i]->setIcon(QIcon(QPixmap::fromImage(image)));
      buttons_[i]->setText(tr("%1 · %2 frames").arg(i + 1).arg(frames));
      buttons_[i]->setEnabled(true);
      shown_ = std::max(shown_, i + 1);
    }, Qt::QueuedConnection);
  }
}

bool GalleryDialog::ready() const { return !candidates_.empty() && shown_ >= std::min(candidates_.size(), buttons_.size()); }

void GalleryDialog::choose(int index) {
  if (index < 0 || index >= static_cast<int>(candidates_.size())) return;
  chosen_ = candidates_[static_cast<std::size_t>(index)];
  ++iteration_;
  candidates_ = kernel::refineCandidates(chosen_, static_cast<std::size_t>(iteration_ - 1) % chosen_.size());
  const Job job = newJob();
  worker_->post([this, job, candidates = candidates_] {
    cancel_ = false;
    renderThumbnails(job, candidates);
  });
}

void GalleryDialog::applyChosen() {
  if (chosen_.empty() && candidates_.empty()) return;  // (the first candidates are still being made)
  const auto& bumps = chosen_.empty() ? candidates_.front() : chosen_;
  kernel::SetTfCommand setTf;  // every unlocked branch
  setTf.points = kernel::specOf(bumps).points;
  try {
    document_.apply(setTf);
    accept();
  } catch (const kernel::InputError& e) {
    caption_->setText(QString::fromStdString(e.what()));
  }
}

}  // namespace lwv::studio
