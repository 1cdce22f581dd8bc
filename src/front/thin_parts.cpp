#include "front/thin_parts.hpp"

#include "front/pixel_components.hpp"
#include "front/row_strips.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace curvesmooth {

namespace {

// OpenCV's MORPH_ELLIPSE disk united with its transpose. The ellipse of 5 and 7 px is not symmetric under
// transposition (the 5 px one has 1 pixel in its first row and 3 in its first column), and then neither were the
// thin parts: 399 of 400 random masks' parts differed from the transpose of their transpose's (BENCHMARKS.md,
// session 17), and smooth() solves a square mask in whichever orientation compares smaller.
cv::Mat symmetric_disk(int diameter) {
  const cv::Mat ellipse = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(diameter, diameter));
  return ellipse | ellipse.t();
}

// One component of what the opening removed, in its bounding box: 255 at its pixels in `mask` (box-sized).
struct Piece {
  cv::Rect box;
  long area = 0;
  cv::Mat mask;
};

// Geodesic distances (8-neighbour steps of 1 and sqrt 2) inside the piece from one pixel (box coordinates) into
// `distance` (infinity outside the piece); returns the largest.
double farthest_from(const Piece& piece, int start, std::vector<double>& distance) {
  const int w = piece.box.width, h = piece.box.height;
  std::fill(distance.begin(), distance.end(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[start] = 0.0;
  queue.push({0.0, start});
  double farthest = 0.0;
  while (!queue.empty()) {
    const auto [d, index] = queue.top();
    queue.pop();
    if (d > distance[index]) continue;
    farthest = std::max(farthest, d);
    const int x = index % w, y = index / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        if (piece.mask.at<unsigned char>(ny, nx) == 0) continue;
        const double next = d + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
        const int neighbour = ny * w + nx;
        if (next < distance[neighbour]) distance[neighbour] = next, queue.push({next, neighbour});
      }
  }
  return farthest;
}

// Two sweeps: the farthest pixel from any pixel is an end of a long path, and the farthest from it is the
// other end (exact on a band or a tree of bands, a lower bound in general). Independent of the image's
// orientation, as a mask and its transpose must have the same thin parts: the first sweep runs from the piece's
// first pixel in row order and from its first in column order (the transpose's first in row order), the second
// from every pixel at the first's largest distance (a tie that the queue's order would break by index), and the
// longest is kept. The distances themselves are the same bits either way: the same sums in the same order.
double geodesic_diameter(const Piece& piece) {
  const int w = piece.box.width, h = piece.box.height;
  const auto in_piece = [&](int x, int y) { return piece.mask.at<unsigned char>(y, x) != 0; };
  int by_rows = -1, by_columns = -1;
  for (int i = 0; i < w * h && by_rows < 0; ++i)
    if (in_piece(i % w, i / w)) by_rows = i;
  for (int i = 0; i < w * h && by_columns < 0; ++i)
    if (in_piece(i / h, i % h)) by_columns = (i % h) * w + i / h;
  std::vector<double> distance(static_cast<std::size_t>(piece.box.area()));
  std::vector<int> starts{by_rows}, ends;
  if (by_columns != by_rows) starts.push_back(by_columns);
  for (const int start : starts) {
    const double farthest = farthest_from(piece, start, distance);
    for (int i = 0; i < w * h; ++i)
      if (distance[i] == farthest) ends.push_back(i);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  double longest = 0.0;
  for (const int end : ends) longest = std::max(longest, farthest_from(piece, end, distance));
  return longest;
}

// Per pixel of `candidates`: 2 max(distance to outside `inside`) - 1 over the candidates within the disk of
// `diameter`, at least 1 px; 0 elsewhere (CV_32FC1).
cv::Mat width_map(const cv::Mat& inside, const cv::Mat& candidates, int diameter) {
  cv::Mat to_other_side, among_candidates(inside.size(), CV_32FC1, cv::Scalar(0.0f)), widest;
  cv::distanceTransform(inside, to_other_side, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  to_other_side.copyTo(among_candidates, candidates);
  cv::dilate(among_candidates, widest, symmetric_disk(diameter));
  cv::Mat width = cv::max(2.0 * widest - 1.0, 1.0);
  cv::Mat result(inside.size(), CV_32FC1, cv::Scalar(0.0f));
  width.copyTo(result, candidates);
  return result;
}

// width_map's values in `box` (box-sized), computed on the box grown by `reach` only when that is cheaper than the
// whole image's map, which `whole` then holds. Every candidate pixel is less than b R + 1 from the other side
// (narrow pixels: less than half the opening's diameter + 1; pixels of a small opened piece, area below
// pi (b R)^2 with b = body_radii: less than b R + 1), so within the box grown by diameter / 2 + b R + 2 the distances
// that the dilation reads from within diameter / 2 of `box` have their nearest other-side pixel inside it: the same
// values as the whole map's.
cv::Mat width_map_in(const cv::Mat& inside, const cv::Mat& candidates, int diameter, const cv::Rect& box, int reach,
                     long& budget, cv::Mat& whole) {
  if (!whole.empty()) return whole(box);
  const cv::Rect grown = cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
                         cv::Rect(0, 0, inside.cols, inside.rows);
  budget -= grown.area();
  if (budget < 0) {  // the pieces' boxes add up to more than the image: one map for all
    whole = width_map(inside, candidates, diameter);
    return whole(box);
  }
  const cv::Rect local(box.x - grown.x, box.y - grown.y, box.width, box.height);
  return width_map(inside(grown), candidates(grown), diameter)(local).clone();
}

// The gaps that join beads to the pieces next to them. A bead is a piece of the candidates that is all narrow (it
// touches nothing the opening kept) and holds a square of side s = 2 gap + 1 of narrow pixels (it is as wide as the
// gaps it bridges: chains of pixel noise are not beads); its gaps are the pixels outside `inside` within `gap` of
// it that a closing of the narrow pixels by that square fills. Two objects a pixel apart are not joined: the rims
// along their sides touch what the opening kept of them, and small blobs the opening keeps whole (touching nuclei)
// are not narrow. The tests are OpenCV's dilate, erode and closing at each pixel, borders included (outside the
// image nothing is set for a dilation, everything for an erosion), read only around beads.
std::vector<cv::Point> bead_gaps(const cv::Mat& inside, const cv::Mat& opened, const cv::Mat& narrow,
                                 const RunComponents& pieces, int gap) {
  std::vector<cv::Point> gaps;
  if (gap <= 0) return gaps;
  const int w = inside.cols, h = inside.rows;
  const auto in_image = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
  const auto set_at = [](const cv::Mat& m, int x, int y) { return m.at<unsigned char>(y, x) != 0; };
  // Whether the square of radius r around (x, y) meets `m` (a dilation's value), or lies in it (an erosion's).
  const auto meets = [&](const cv::Mat& m, int x, int y, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (in_image(x + dx, y + dy) && set_at(m, x + dx, y + dy)) return true;
    return false;
  };
  const auto within = [&](const cv::Mat& m, int x, int y, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (in_image(x + dx, y + dy) && !set_at(m, x + dx, y + dy)) return false;
    return true;
  };
  // Per piece: 1 once a pixel touches what the opening kept (8-neighbours), 2 once one holds the square. Whatever the
  // order of its pixels, a piece ends at 2 exactly when none touches and one holds the square: the pieces are read
  // run by run.
  const auto each_pixel = [&](auto&& wanted, auto&& visit) {  // visit(piece, x, y) at each pixel of a wanted piece
    for (std::size_t k = 0; k < pieces.runs.size(); ++k) {
      const int piece = pieces.component[k];
      if (!wanted(piece)) continue;
      const RunComponents::Run& run = pieces.runs[k];
      for (int x = run.x0; x < run.x1; ++x) visit(piece, x, run.y);
    }
  };
  std::vector<unsigned char> seen(static_cast<std::size_t>(pieces.count), 0);
  each_pixel([&](int label) { return !(seen[label] & 1); }, [&](int label, int x, int y) {
    if (seen[label] & 1) return;
    if (meets(opened, x, y, 1)) seen[label] |= 1;
    else if (!(seen[label] & 2) && within(narrow, x, y, gap)) seen[label] |= 2;
  });
  each_pixel([&](int label) { return seen[label] == 2; }, [&](int, int x, int y) {
    for (int dy = -gap; dy <= gap; ++dy)
      for (int dx = -gap; dx <= gap; ++dx) {
        const int px = x + dx, py = y + dy;
        if (!in_image(px, py) || set_at(inside, px, py)) continue;
        // The closing at p: every square of radius gap around p's neighbours q meets the narrow pixels (a q outside
        // the image is left out of the erosion).
        bool closed = true;
        for (int qy = py - gap; closed && qy <= py + gap; ++qy)
          for (int qx = px - gap; closed && qx <= px + gap; ++qx)
            if (in_image(qx, qy) && !meets(narrow, qx, qy, gap)) closed = false;
        if (closed) gaps.push_back({px, py});
      }
  });
  std::sort(gaps.begin(), gaps.end(), [](const cv::Point& a, const cv::Point& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  gaps.erase(std::unique(gaps.begin(), gaps.end()), gaps.end());
  return gaps;
}

// The body: what the opening kept, less its pieces smaller than body_area. A band cut by noise into beads a little
// wider than R leaves those beads in the opening, and the band is the beads and what joins them; a speck that wide
// is a small piece too, and with no narrow pixels it is not a candidate. By runs, with no label image.
cv::Mat body_of(const cv::Mat& opened, double body_area) { return components_at_least(opened, 8, body_area); }

// a - b, saturated at 0 (cv::subtract's), by strips.
cv::Mat difference(const cv::Mat& a, const cv::Mat& b) {
  return made_by_strips(a.size(), a.type(), [&](int y0, int y1, const cv::Mat& strip) {
    cv::subtract(a.rowRange(y0, y1), b.rowRange(y0, y1), strip);
  });
}

// A thin part's lambda floor (pixel units) on its box, to be painted where `raise` is set.
struct PartFloor {
  cv::Rect box;
  cv::Mat floor, raise;
};

// The thin, long parts of `inside` (255 / 0): appends each one's floor to `floors` and paints its gap pixels into
// `gaps` (made, all zero, at the first part), and returns how many there were.
int find_parts(const cv::Mat& inside, double radius_px, const ThinPartSettings& settings,
               std::vector<PartFloor>& floors, cv::Mat& gaps) {
  // Opening by a disk of diameter R removes every part narrower than R, which is what TV-L1 at radius R removes
  // from a band (docs/SPEC.md section 2); the smallest odd kernel at least R + 1 px wide (R 4: 5 px; R 3.3: 5 px,
  // where flooring took 3 px and left the bands of 3 to 3.3 px that TV-L1 removes out of the candidates).
  const int diameter = std::max(3, 2 * static_cast<int>(std::ceil(radius_px / 2.0)) + 1);
  const cv::Mat disk = symmetric_disk(diameter);
  cv::Mat opened;
  cv::morphologyEx(inside, opened, cv::MORPH_OPEN, disk);
  const cv::Mat narrow = difference(inside, opened);
  const cv::Mat body = body_of(opened, settings.body_radii * settings.body_radii * M_PI * radius_px * radius_px);
  const cv::Mat candidates = difference(inside, body);
  cv::Mat touching_body;
  cv::dilate(body, touching_body, cv::Mat());  // pixels next to the body (8-neighbours)
  // Beads join across gaps up to join_gap_px wide: noise that cuts a band where its two sides cross leaves beads a
  // pixel apart, and the band is the beads and the gaps between them (bead_gaps). The gaps are few: only then are
  // the pieces found again.
  RunComponents pieces = run_components(candidates, 8);
  const std::vector<cv::Point> gap_pixels = bead_gaps(inside, opened, narrow, pieces, settings.join_gap_px);
  opened.release();
  if (!gap_pixels.empty()) {
    cv::Mat joined = candidates.clone();
    for (const cv::Point& p : gap_pixels) joined.at<unsigned char>(p) = 255;
    pieces = run_components(joined, 8);
  }
  const ComponentRuns grouped = component_runs(pieces);
  // Each pixel's width: 2 max(distance to the other side) - 1 within a disk of radius R / 2 among the candidates
  // (no band narrower than R is wider than that disk), so a twig that tapers gets the floor of its own width
  // where it is thin, not of its widest point. Made per piece on its own box (width_map_in).
  cv::Mat whole_width;  // the whole image's width map, once the pieces' own boxes would cost more
  long width_budget = static_cast<long>(inside.total());
  const int reach = diameter / 2 + static_cast<int>(std::ceil(settings.body_radii * radius_px)) + 2;
  const double min_length = settings.min_length_radii * radius_px;
  int thin = 0;
  for (int c = 0; c < pieces.count; ++c) {
    // A path through the piece is at most area * sqrt(2) long: the cheap test first. Then the length, which needs
    // only the piece: most pieces are specks shorter than min_length or than elongation widths of at least 1 px, and
    // skip the width map (a distance transform and a dilation of the box grown by `reach`).
    if (grouped.area[c] * std::sqrt(2.0) + 1.0 < min_length) continue;
    const Piece piece{grouped.box[c], grouped.area[c], grouped.mask(pieces, c, grouped.box[c])};
    const double length = geodesic_diameter(piece) + 1.0;
    if (length < min_length || length < settings.elongation) continue;
    const cv::Mat& whole = piece.mask;  // the part and its gaps
    const cv::Mat part = whole & candidates(piece.box);
    // The piece's width is its narrow pixels' median (the beads are wider than the band that threads them).
    const cv::Mat part_narrow = part & narrow(piece.box);
    std::vector<float> widths;
    const cv::Mat width_box =
        width_map_in(inside, candidates, diameter, piece.box, reach, width_budget, whole_width);
    for (int y = 0; y < part_narrow.rows; ++y)
      for (int x = 0; x < part_narrow.cols; ++x)
        if (part_narrow.at<unsigned char>(y, x) != 0) widths.push_back(width_box.at<float>(y, x));
    if (widths.empty()) continue;
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    const double width = widths[widths.size() / 2];
    const int attached = cv::countNonZero(part & touching_body(piece.box));
    if (length < settings.elongation * width || length < min_length) continue;
    if (piece.area > settings.max_fill * length * width) continue;
    if (attached > settings.max_attached * length) continue;
    // Each pixel's floor 2 / (keep_width w), where it asks more than the base lambda 2 / R; a gap's w is the part's.
    const cv::Mat part_gaps = whole & ~candidates(piece.box);
    cv::Mat widths_here = width_box.clone();
    widths_here.setTo(width, part_gaps);
    cv::Mat floor = 2.0 / (settings.keep_width * widths_here);
    const cv::Mat raise = whole & (floor > 2.0 / radius_px);
    if (cv::countNonZero(raise) == 0) continue;
    if (cv::countNonZero(part_gaps) > 0) {
      if (gaps.empty()) gaps = cv::Mat(inside.size(), CV_8UC1, cv::Scalar(0));
      gaps(piece.box).setTo(255, part_gaps);
    }
    floors.push_back(PartFloor{piece.box, floor, raise});
    ++thin;
  }
  return thin;
}

}  // namespace

ThinParts find_thin_parts(const cv::Mat& binary, double radius_px, const ThinPartSettings& settings) {
  CV_Assert(binary.type() == CV_8UC1 && radius_px > 0.0);
  ThinParts parts;
  cv::Mat inside = non_zero_mask(binary);
  std::vector<PartFloor> floors;
  parts.foreground = find_parts(inside, radius_px, settings, floors, parts.joined);
  for_row_strips(inside.rows, inside.cols, [&](int y0, int y1) {  // the background's turn, in the same pixels
    const cv::Mat strip = inside.rowRange(y0, y1);
    cv::bitwise_not(strip, strip);
  });
  parts.background = find_parts(inside, radius_px, settings, floors, parts.cut);
  if (floors.empty()) return parts;
  // The floor also holds within about R / 2 of each part: the fidelity there decides whether the part's sides
  // may move, and the part's own pixels are only its inside. Painted and spread on the parts' box grown by the
  // spread only: outside it the floor is 0, and the dilation ignores what lies beyond its image, where the whole
  // image's would read zeros below the values (>= 0) it takes the largest of: the same bits.
  const int reach = 2 * static_cast<int>(std::ceil(radius_px / 2.0)) + 1;
  cv::Rect box = floors.front().box;
  for (const PartFloor& part : floors) box |= part.box;
  const int spread = reach / 2;
  box = cv::Rect(box.x - spread, box.y - spread, box.width + 2 * spread, box.height + 2 * spread) &
        cv::Rect(0, 0, binary.cols, binary.rows);
  cv::Mat canvas(box.size(), CV_32FC1, cv::Scalar(0.0f));
  for (PartFloor& part : floors) {
    cv::Mat region = canvas(part.box - box.tl());
    cv::max(region, part.floor, part.floor);  // parts do not overlap; keeps what a wider neighbour's reach painted
    part.floor.copyTo(region, part.raise);
  }
  cv::dilate(canvas, parts.lambda_px.value, symmetric_disk(reach));
  parts.lambda_px.origin = box.tl();
  parts.lambda_px.image = binary.size();
  parts.lambda_px.pixel = 1.0;
  return parts;
}

}  // namespace curvesmooth
