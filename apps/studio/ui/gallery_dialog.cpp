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

#include "common/input_error.hpp"
#include "render/transfer_function_spec.hpp"
#include "ui/image_convert.hpp"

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
  startWith(method);
  connect(methodBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
    setMethod(i == 0 ? kernel::GalleryMethod::Reveal : kernel::GalleryMethod::Vpt);
  });
}

void GalleryDialog::setMethod(kernel::GalleryMethod method) {
  const QSignalBlocker quiet(methodBox_);
  methodBox_->setCurrentIndex(method == kernel::GalleryMethod::Reveal ? 0 : 1);
  if (method != method_) startWith(method);
}

void GalleryDialog::startWith(kernel::GalleryMethod method) {
  method_ = method;
  iteration_ = 0;
  chosen_.clear();
  renderer_->setView(document_.camera(), {kThumbWidth, kThumbHeight}, document_.settings());
  candidates_ = kernel::firstIteration(method, document_.bundle().volume.view(), *renderer_).candidates;
  renderThumbnails();
}

void GalleryDialog::renderThumbnails() {
  renderer_->setView(document_.camera(), {kThumbWidth, kThumbHeight}, document_.settings());
  const QString first = method_ == kernel::GalleryMethod::Reveal
                            ? tr("Six candidates, each showing something the others do not: click the best to refine it")
                            : tr("The paper's six candidates, each with one bump lowered to 0.3: click the best to refine it");
  caption_->setText(iteration_ == 0 ? first
                                    : tr("Iteration %1: six heights of bump %2 of the chosen candidate").arg(iteration_).arg(
                                          (iteration_ - 1) % std::max<int>(1, static_cast<int>(chosen_.size())) + 1));
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    buttons_[i]->setVisible(i < candidates_.size());
    if (i >= candidates_.size()) continue;
    renderer_->setTables(kernel::tableFrom(kernel::specOf(candidates_[i]), renderer_->branches().size()));  // (splits included)
    const auto result = kernel::renderProgressively(*renderer_, kStopRmse);
    buttons_[i]->setIcon(QIcon(QPixmap::fromImage(toQImage(result.image))));
    buttons_[i]->setText(tr("%1 · %2 frames").arg(i + 1).arg(result.frames));
  }
}

void GalleryDialog::choose(int index) {
  if (index < 0 || index >= static_cast<int>(candidates_.size())) return;
  chosen_ = candidates_[static_cast<std::size_t>(index)];
  ++iteration_;
  candidates_ = kernel::refineCandidates(chosen_, static_cast<std::size_t>(iteration_ - 1) % chosen_.size());
  renderThumbnails();
}

void GalleryDialog::applyChosen() {
  const auto& bumps = chosen_.empty() ? candidates_.front() : chosen_;
  kernel::SessionOperation op;
  op.kind = kernel::SessionOperation::Kind::Command;
  op.name = "set-tf";
  op.tfPoints = kernel::specOf(bumps).points;
  try {
    document_.apply(op);
    accept();
  } catch (const kernel::InputError& e) {
    caption_->setText(QString::fromStdString(e.what()));
  }
}

}  // namespace lwv::studio
