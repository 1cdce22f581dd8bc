#pragma once
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/options.hpp>
#include <curvesmooth/render.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace curvesmooth {

/// What the background's phi is when the labels are reassembled (SPEC.md section 2 units; docs/SPEC.md, "Label
/// images").
enum class BackgroundRule {  // the values are fixed: TouchingGroups, the default, came last
  OwnLevelSet,     // the background is smoothed like a label (its own level set on its own adaptive mesh of the
                   // whole image). The most expensive: on 2500 touching cells, 1000 x 1000 px, 2.4 times the time of
                   // TouchingGroups, whose output differed from it in 0.5 % of the pixels
  Complement,      // phi_bg = -min_k phi_k: background exactly where every label's phi >= 0. Cheaper, but where
                   // two labels touch, both level sets round off the ends of their shared edge or stop short of a
                   // jagged stretch of it (the L1 fidelity is flat across a zigzag), and background opens there
  TouchingGroups,  // the background's level set as the complement of the labels' union, smoothed group by group:
                   // labels that touch (4-neighbour pixels) form a group, a group of two or more is smoothed once
                   // more as one region on its own crop, and phi_bg = -min over the groups' level sets (a lone
                   // label's is its own). TV-L1 is symmetric under complement, so this is OwnLevelSet with the
                   // groups apart from each other: a gap between labels that do not touch is theirs to close
};

/// Options of smooth_labels: the smoothing of each label plus what makes a label image.
struct LabelOptions {
  Options smoothing;         // per label; lambda is the one of the whole image (effective_lambda(smoothing, W, H))
  int background_label = 0;  // pixels of this value are background; every other value is a label
  BackgroundRule background_rule = BackgroundRule::TouchingGroups;
  double margin_radii = 3.0; // a label's crop is its bounding box grown by margin_radii * R + 2 pixels,
                             // R = 2 / (lambda * p) the smoothing radius in pixels, clipped to the image
};

/// One smoothed boundary ring of one label. `contour.parent` indexes the same LabelResult::contours.
struct LabelContour {
  Contour contour;  // pixel coordinates (geometry.hpp)
  int label = 0;
};

/// What happened to one input label.
struct LabelStats {
  int label = 0;
  int input_pixels = 0;
  int output_pixels = 0;  // 0 = the label vanished (below the smoothing scale)
  cv::Rect crop;          // the sub-image it was smoothed in, pixels
  SmoothReport report;    // of its own level set on its own adaptive mesh (lambda as the whole image's)
};

struct LabelResult {
  cv::Mat labels;                     // the smoothed label image, same size and type as the input
  std::vector<LabelContour> contours; // boundaries of the output partition, per label, pixel coordinates
  std::vector<LabelStats> per_label;  // one per input label, in increasing label order
  int width = 0;
  int height = 0;
  int background_label = 0;
  BackgroundRule background_rule = BackgroundRule::TouchingGroups;  // the rule the background's phi came from
  double lambda = 0.0;   // normalized units (longer image side = 1)
  double seconds = 0.0;  // wall time of the whole call
};

/// Smooths every label of a label image on its own and reassembles the results as a partition.
///
/// Each label k is smoothed as a binary mask (k against everything else) inside its crop, with the
/// lambda and pixel size of the whole image, giving phi_k (negative inside; +infinity outside the crop).
/// The background is one more label, with phi_bg as options.background_rule says (by default -min over the
/// level sets of the groups of touching labels, each group smoothed as one region; its own level set with
/// OwnLevelSet; -min_k phi_k with Complement). Each pixel takes the label, background included, whose
/// phi is smallest at its centre (the most inside; an exact tie goes to the smaller id, and to the background
/// but with OwnLevelSet). So every
/// pixel gets exactly one label and the output's labels are a subset of the input's. Contours are the
/// zero sets of phi_k - min_{j != k} phi_j (background included) sampled at pixel centres, so
/// neighbours share their boundary exactly and rasterize() of a label's contours gives that label's pixels.
/// Cost: one adaptive smoothing per label on its crop and one per group of touching labels on the group's
/// crop (in parallel on options.smoothing.threads threads, OpenMP; OwnLevelSet: one of the whole background
/// instead of the groups), and a few passes over the pixels.
/// \pre labels is non-empty, single-channel, CV_8U, CV_16U or CV_32S.
/// \throw InvalidInput for a bad image or option.
LabelResult smooth_labels(const cv::Mat& labels, const LabelOptions& options = {});

/// smooth_labels with background 0 and the default margin.
LabelResult smooth_labels(const cv::Mat& labels, const Options& options);

/// The contours of a LabelResult as JSON:
/// {"width": W, "height": H, "contours": [{"points": [[x, y], ...], "hole": b, "parent": i, "label": k}, ...]}.
/// Coordinates rounded to `precision` decimals (-1: not rounded), as the other contour writers.
/// \throw InvalidInput for a precision outside -1 to 17.
std::string label_contours_to_json(const LabelResult& result, int precision = -1);

/// The contours of a LabelResult as GeoJSON (RFC 7946, as contours_to_geojson): one Feature per label,
/// in label order, properties {"label": k}, geometry a MultiPolygon of its pieces (each an outer ring with
/// its holes). Where two labels touch, both sides of the shared edge have the same points, bit for bit (and
/// still after rounding to `precision` decimals; -1: not rounded).
/// \throw InvalidInput for a precision outside -1 to 17.
std::string label_contours_to_geojson(const LabelResult& result, int precision = -1);

/// Per-label statistics as JSON: {"width", "height", "lambda", "radius_px", "seconds", "background_label",
/// "background_rule" ("touching_groups", "own_level_set" or "complement"), "labels_in", "labels_out", "labels":
/// [{"label", "input_pixels", "output_pixels", "crop": [x, y, w, h], "energy", "vertices", "cycles", "stop",
/// "seconds"}, ...]}.
std::string label_stats_to_json(const LabelResult& result);

/// A colour per label (BGR), fixed by the label id (golden-ratio hues), never the background's grey.
cv::Scalar label_colour(int label);

/// The overlay of a label smoothing: `image` as draw_overlay draws it (style.image_gain, style.scale),
/// the input labels' pixel-edge boundaries in style.input_colour, then each label's smoothed boundary
/// in label_colour(label), anti-aliased at subpixel accuracy.
/// \pre input_labels has image's size; \throw InvalidInput otherwise.
cv::Mat draw_label_overlay(const cv::Mat& image, const cv::Mat& input_labels, const LabelResult& result,
                           const OverlayStyle& style = {});

}  // namespace curvesmooth
