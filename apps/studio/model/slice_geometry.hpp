// The slice views' geometry and pixels, without widgets (issue 27 item 6): which index axes an
// axial, coronal or sagittal slice shows and which way round (as Slicer shows them: axial and
// coronal with the patient's right on the screen's left, axial anterior up, coronal and sagittal
// superior up, sagittal anterior on the right), window/level in the volume's own units, and the
// slice image itself — one 2-D pass over the voxels of one slice, the branch labels blended over
// it in their colours. A slice of a 512² CT takes a few milliseconds: made on the GUI thread, once
// per change of what the view shows (its slice, the window, the colours), never a whole volume.
#pragma once

#include <QImage>
#include <QString>

#include <array>
#include <optional>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/transfer_function.hpp>
#include <lwv/volume.hpp>

#include "core/volume/volume.hpp"

namespace lwv::studio {

enum class SliceAxis { Axial, Coronal, Sagittal };

/// "Axial", "Coronal", "Sagittal".
QString sliceAxisName(SliceAxis axis);

/// Where the image of a slice lies in the index grid. Image column c runs along index axis
/// `uAxis` (reversed when uFlip), row r (top to bottom) along `vAxis` (reversed when vFlip); the
/// slice is the plane of index `normal` along `nAxis`.
struct SliceGeometry {
  int uAxis = 0, vAxis = 1, nAxis = 2;
  bool uFlip = false, vFlip = false;
  int width = 0, height = 0;  ///< the image's size in voxels: dims[uAxis], dims[vAxis]
  int depth = 0;              ///< slices along nAxis: dims[nAxis]
  double pixelWidth = 1, pixelHeight = 1;  ///< the spacing along uAxis and vAxis (world units)

  /// The voxel at image pixel (column, row) of slice `index` (no bounds check).
  std::array<int, 3> voxelAt(int column, int row, int index) const;
  /// The image pixel (column, row) that shows `voxel` (its nAxis coordinate is the slice's).
  std::array<int, 2> pixelOf(const std::array<int, 3>& voxel) const;
};

/// The geometry of `axis` for a volume of `dims` lying as `orientation` says (the identity, as
/// LPS, where the file gave none: x to the left, y posterior, z superior).
SliceGeometry sliceGeometry(SliceAxis axis, const lwv::Dims& dims, const std::array<double, 3>& spacing,
                            const kernel::Orientation& orientation);

/// Window/level in the volume's units: values below level − window/2 are black, above
/// level + window/2 white, linear between.
struct WindowLevel {
  double window = 1, level = 0.5;
  bool operator==(const WindowLevel&) const = default;
};

/// The grey of `value` in [0,1].
double greyOf(double value, const WindowLevel& wl);
/// The volume's full range: window max − min (1 for a constant volume), level its middle.
WindowLevel fullRange(double minValue, double maxValue);
/// A left-drag from `start` by (dx, dy) pixels, as in Slicer: right widens the window, left narrows
/// it (never below range/1000); down lowers the level (brighter), up raises it. `range` is the
/// volume's max − min: one pixel moves either by range/256.
WindowLevel dragged(const WindowLevel& start, double dx, double dy, double range);

struct WindowPreset {
  QString name;
  WindowLevel windowLevel;
};
/// "Full range", and for a volume in Hounsfield units (min ≤ −500, max ≥ 300) Slicer's CT presets:
/// abdomen (W 350, L 40), bone (1000, 400), brain (100, 50), lung (1400, −500).
std::vector<WindowPreset> windowPresets(double minValue, double maxValue);

/// A branch's colour in the overlay: the opacity-weighted mean colour of its table row (straight
/// RGB, what the branch list shows) and whether the branch shows at all (a row with some opacity,
/// not hidden). One per row of the table.
struct OverlayColour {
  std::array<float, 3> rgb{0.5f, 0.5f, 0.5f};
  bool shown = false;
};
OverlayColour overlayColour(const lwv::TransferFunctionTable& table, lwv::BranchId branch);
std::vector<OverlayColour> overlayColours(const lwv::TransferFunctionTable& table);

/// What a slice image shows.
struct SliceStyle {
  WindowLevel windowLevel;
  /// The labels' opacity over the grey (0: no overlay): a voxel of a shown branch is
  /// grey·(1 − a) + colour·a, a = opacity, twice that (at most 1) on the border between two labels.
  float overlayOpacity = 0.4f;
};

/// The grey of one component as a byte: lround(255 · c).
inline int toByte(double c) { return static_cast<int>(c * 255.0 + 0.5); }

/// Slice `index` as an opaque image of geometry.width × geometry.height (QImage::Format_RGB32), one
/// pixel per voxel. `labels` may be empty (no overlay); `colours` has one entry per branch id
/// (ids beyond it show no overlay).
QImage sliceImage(const lwv::VolumeView& volume, const lwv::LabelView& labels, const std::vector<OverlayColour>& colours,
                  const SliceGeometry& geometry, int index, const SliceStyle& style);

/// The voxel a click in the 3-D view points at: the most visible sample under it (the annotation
/// anchor's rule, kernel::anchorUnder), rounded to the nearest voxel; nullopt when nothing visible.
std::optional<std::array<int, 3>> voxelUnder(const std::vector<lwv::RayTrace>& traces, const lwv::Dims& dims);

}  // namespace lwv::studio
