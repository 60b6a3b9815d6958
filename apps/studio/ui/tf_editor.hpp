// A plot of the selected branch's local transfer function: opacity over the value range (the
// curve) with each bin's colour beneath it. Shows the first selected branch, else a hint.
#pragma once

#include <QWidget>

#include "model/studio_document.hpp"

namespace lwv::studio {

class TransferFunctionPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TransferFunctionPlot(StudioDocument& document, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {280, 140}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  StudioDocument& document_;
};

}  // namespace lwv::studio
