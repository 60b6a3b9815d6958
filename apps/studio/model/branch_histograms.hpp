// Each branch's histogram of values, what the TF panel draws its curve over: the voxels the
// bundle labels with the branch, counted in the table's bins (values normalized over the volume's
// range, as the transfer function reads them). One pass over the volume, made once per bundle on
// a worker thread (HistogramTask): a chest CT's hundred million voxels take too long for the GUI.
#pragma once

#include <QObject>

#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "bundle/bundle.hpp"

namespace lwv::studio {

struct BranchHistograms {
  std::size_t bins = 0;
  std::vector<std::vector<std::uint32_t>> counts;  ///< per branch of the bundle, `bins` each
};

BranchHistograms branchHistograms(const kernel::Bundle& bundle, std::size_t bins);

/// Computes a bundle's histograms on its own thread; `ready` comes on the GUI thread. Destroying
/// the task waits for the thread (it reads the bundle, which it keeps alive meanwhile).
class HistogramTask : public QObject {
  Q_OBJECT

 public:
  HistogramTask(std::shared_ptr<const kernel::Bundle> bundle, std::size_t bins, QObject* parent = nullptr);
  ~HistogramTask() override;

 signals:
  void ready(std::shared_ptr<const BranchHistograms> histograms);

 private:
  std::thread thread_;
};

}  // namespace lwv::studio
