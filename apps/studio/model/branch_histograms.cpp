#include "model/branch_histograms.hpp"

#include <algorithm>

namespace lwv::studio {

BranchHistograms branchHistograms(const kernel::Bundle& bundle, std::size_t bins) {
  BranchHistograms out;
  out.bins = bins;
  out.counts.assign(bundle.branches.size(), std::vector<std::uint32_t>(bins, 0));
  const auto view = bundle.volume.view();
  const std::size_t n = std::min(bundle.labels.size(), view.size());
  for (std::size_t i = 0; i < n; ++i) {
    const lwv::BranchId b = bundle.labels[i];
    if (b >= out.counts.size()) continue;
    const double v = view.normalizedAt(i);
    const auto bin = std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, v) * static_cast<double>(bins)));
    ++out.counts[b][bin];
  }
  return out;
}

HistogramTask::HistogramTask(std::shared_ptr<const kernel::Bundle> bundle, std::size_t bins, QObject* parent) : QObject(parent) {
  thread_ = std::thread([this, bundle = std::move(bundle), bins] {
    auto histograms = std::make_shared<const BranchHistograms>(branchHistograms(*bundle, bins));
    // Queued to this object: dropped if it is gone by then (the destructor joined us first).
    QMetaObject::invokeMethod(this, [this, histograms] { emit ready(histograms); }, Qt::QueuedConnection);
  });
}

HistogramTask::~HistogramTask() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace lwv::studio
