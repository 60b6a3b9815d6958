// The reveal gallery (lwv's default; the VPT paper's method stays as GalleryMethod::Vpt): each
// candidate reveals one material (or two neighbours) with the others faint and the background
// transparent, heights accumulated through each material's thickness; a pool of such candidates
// is previewed cheaply and six are kept for the diversity of their images — the most structured
// first, then each the one farthest (image RMSE) from those kept. Refinement varies one bump's
// height as in the paper, through the same path-length scaling, so that every step moves the image.
#pragma once

#include <string>
#include <vector>

#include <lwv/image.hpp>

#include "editing/gallery/design_gallery.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

enum class GalleryMethod { Reveal, Vpt };
const char* toString(GalleryMethod method);

constexpr double kRevealHeight = 0.9;    ///< a revealed material: 90% opaque through its thickness
constexpr double kFaintHeight = 0.03;    ///< the others: a hint of context (seven in front stay under 20%)
constexpr double kDistinctRmse = 0.01;   ///< two thumbnails closer than this count as one

/// What a thumbnail shows: empty (almost nothing drawn), a flat box (what is drawn covers 90% of
/// the volume box's silhouette `box`, and averaged over cells a sixteenth of the width wide, 90% of
/// the filled cells take at most three grey levels ±0.02 of their unpremultiplied colour, as the
/// faces of a box do, noisy or not), or structure (a shape or shading the box does not have).
/// A `box` of another size than the image: the box criterion is left out.
enum class ImageContent { Empty, Flat, Structure };
ImageContent contentOf(const lwv::Image& image, const lwv::Image& box);

/// How many images differ from every earlier one by more than kDistinctRmse (image RMSE).
std::size_t distinctImages(const std::vector<lwv::Image>& images);

/// The volume box's silhouette in the renderer's current view (everything opaque); leaves that
/// table in the renderer.
lwv::Image boxSilhouette(RendererSession& renderer);
const char* toString(ImageContent content);

/// The pool: one candidate per non-background material revealed; where those are fewer than
/// `count`, or `extended`, each pair of neighbours too, then the background at heights 0.15, 0.4,
/// 0.9. (The extended pool starts with the plain one.)
std::vector<std::vector<GalleryBump>> revealPool(const std::vector<GalleryBump>& materials, std::size_t count, bool extended = false);

/// Indices (ascending) of up to `count` images chosen for structure and diversity: those showing
/// structure before the others, each next one the farthest from those chosen; images closer than
/// kDistinctRmse to a chosen one come only when nothing else is left.
std::vector<std::size_t> chooseDiverse(const std::vector<lwv::Image>& previews, const lwv::Image& box, std::size_t count);

/// The first iteration of either method with the renderer's current view. Reveal renders the
/// pool as quick previews (half the image, a one-voxel step) to choose from; where the six chosen
/// single materials do not all differ by 1.5 × kDistinctRmse, from the extended pool.
struct FirstIteration {
  std::vector<GalleryBump> bumps;                   ///< the materials (all at their base heights)
  std::vector<std::vector<GalleryBump>> candidates;
};
FirstIteration firstIteration(GalleryMethod method, const lwv::VolumeView& volume, RendererSession& renderer,
                              const GalleryOptions& options = {});

}  // namespace lwv::kernel
