#include "front/thin_parts.hpp"
#include "solve/lambda_field.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include <random>

using namespace curvesmooth;

namespace {

// A disk of radius 30 px with a straight band `width` px wide and 80 px long sticking out of it.
cv::Mat disk_with_band(int width) {
  cv::Mat mask(128, 200, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {50, 64}, 30, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(78, 64 - width / 2, 80, width)).setTo(255);
  return mask;
}

float floor_at(const ThinParts& parts, int x, int y) {
  return static_cast<float>(parts.lambda_px.at(x + 0.5, y + 0.5));  // 0 outside its box or when empty
}

// The floor as a whole image (0 outside its box); empty when there is none.
cv::Mat whole_floor(const ThinParts& parts) {
  if (parts.lambda_px.empty()) return cv::Mat();
  cv::Mat whole(parts.lambda_px.image, CV_32FC1, cv::Scalar(0.0f));
  parts.lambda_px.value.copyTo(whole(parts.lambda_px.box()));
  return whole;
}

}  // namespace

TEST_CASE("a band thinner than the radius and long is a thin part, and its floor keeps half its width", "[thin]") {
  // Width 3 px: 2 max(distance to the background) - 1 = 2 * 2 - 1 = 3, so lambda = 2 / (0.5 * 3) per pixel.
  const ThinParts parts = find_thin_parts(disk_with_band(3), 4.0);
  CHECK(parts.foreground == 1);
  CHECK(parts.background == 0);
  CHECK(floor_at(parts, 120, 64) == Approx(2.0 / 1.5));
  CHECK(floor_at(parts, 120, 64 + 3) == Approx(2.0 / 1.5));  // within R / 2 of the band: its sides may not move
  CHECK(floor_at(parts, 50, 64) == 0.0f);                     // the disk is not thin
  CHECK(floor_at(parts, 120, 100) == 0.0f);                   // nor is the background far from the band
  // Wider than the radius: the opening keeps it, TV-L1 keeps it, nothing to do.
  CHECK(find_thin_parts(disk_with_band(7), 4.0).lambda_px.empty());
}

TEST_CASE("a tapering twig gets the floor of its own width at each place, not of its widest point", "[thin]") {
  // From the disk, 40 px of band 5 px wide then 40 px of band 3 px wide, at R 8 (both narrower than R).
  // Each pixel's width is 2 max(distance) - 1 within R / 2 among the candidates: 5 and 3, so the floor is
  // 2 / (0.5 * 5) on the wide half and 2 / (0.5 * 3) on the thin one (with one width, the thin end would get the
  // wide half's floor and lose its tip).
  cv::Mat mask(128, 220, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {50, 64}, 30, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(78, 62, 42, 5)).setTo(255);
  mask(cv::Rect(120, 63, 40, 3)).setTo(255);
  const ThinParts parts = find_thin_parts(mask, 8.0);
  REQUIRE(parts.foreground == 1);
  CHECK(floor_at(parts, 150, 64) == Approx(2.0 / 1.5));
  CHECK(floor_at(parts, 95, 64) == Approx(2.0 / 2.5));
}

TEST_CASE("specks, short stubs and clusters of touching disks are not thin parts", "[thin]") {
  cv::Mat mask(100, 100, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {20, 20}, 1, cv::Scalar(255), cv::FILLED);  // a speck
  mask(cv::Rect(60, 20, 6, 3)).setTo(255);                     // a stub 2 widths long
  for (int k = 0; k < 3; ++k) cv::circle(mask, {20 + 4 * k, 70}, 2, cv::Scalar(255), cv::FILLED);  // length 3 widths
  CHECK(find_thin_parts(mask, 4.0).lambda_px.empty());
  // A band 3 px wide must be 4 widths (12 px) and 2 radii long: 10 px is not enough, 16 px is.
  cv::Mat band(40, 40, CV_8UC1, cv::Scalar(0));
  band(cv::Rect(10, 10, 10, 3)).setTo(255);
  CHECK(find_thin_parts(band, 4.0).foreground == 0);
  band(cv::Rect(10, 10, 16, 3)).setTo(255);
  CHECK(find_thin_parts(band, 4.0).foreground == 1);
}

TEST_CASE("a crack into a shape is a thin part of the background", "[thin]") {
  cv::Mat mask(100, 100, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(10, 10, 80, 80)).setTo(255);
  mask(cv::Rect(10, 49, 50, 2)).setTo(0);  // 2 px wide, 50 px long, open at the left side
  const ThinParts parts = find_thin_parts(mask, 4.0);
  CHECK(parts.background == 1);
  CHECK(parts.foreground == 0);
  CHECK(floor_at(parts, 30, 49) > 0.5f);  // at least 2 / R
}

TEST_CASE("pixel noise is a network, not a thin part", "[thin]") {
  // Half the pixels on at random: what the opening removes is one web across the image, far more area than
  // a band of its length and width would have.
  std::mt19937 random(7);
  cv::Mat mask(96, 96, CV_8UC1);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) mask.at<unsigned char>(y, x) = random() % 2 ? 255 : 0;
  const ThinParts parts = find_thin_parts(mask, 4.0);
  const double covered = parts.lambda_px.empty() ? 0.0 : cv::countNonZero(parts.lambda_px.value > 0.0f);
  CHECK(covered < 0.05 * mask.total());
}

TEST_CASE("smooth() keeps a thin band that the paper's model removes, and a speck of its width still goes",
          "[thin][model]") {
  cv::Mat mask = disk_with_band(3);
  cv::circle(mask, {100, 20}, 2, cv::Scalar(255), cv::FILLED);  // a speck 5 px across, no longer than wide
  // At radius 4 px: read from this mask, the radius would be 2 px (one speck is no evidence of noise).
  Options defaults;
  defaults.radius_px = 4.0;
  const Result ours = smooth(mask, defaults);
  CHECK(ours.report.thin_parts == 1);
  Options without = defaults;
  without.keep_thin = false;
  const Result plain = smooth(mask, without);
  CHECK(plain.report.thin_parts == 0);
  // Along the band's middle row: kept by the default, gone without keep_thin (a band narrower than the
  // radius 4 px costs more perimeter than fidelity).
  const int kept = cv::countNonZero(ours.mask(cv::Rect(85, 64, 70, 1)));
  CHECK(kept >= 66);
  CHECK(cv::countNonZero(plain.mask(cv::Rect(85, 64, 70, 1))) == 0);
  CHECK(cv::countNonZero(ours.mask(cv::Rect(95, 15, 11, 11))) == 0);  // the speck
  // The band keeps its place and width: its rows 63..65 inside, 61 and 67 outside, along most of it.
  int right_width = 0;
  for (int x = 90; x < 150; ++x) {
    const bool inside = ours.mask.at<unsigned char>(63, x) && ours.mask.at<unsigned char>(65, x);
    const bool outside = !ours.mask.at<unsigned char>(61, x) && !ours.mask.at<unsigned char>(67, x);
    right_width += inside && outside;
  }
  CHECK(right_width >= 55);
}

TEST_CASE("the solver's lambda is the base one, raised to the floor where a floor is set", "[thin]") {
  // A 4 x 2 pixel image of pixel size 0.25: the floor is 40 on pixel (2, 1) only.
  PixelMap floor;
  floor.value = cv::Mat(2, 4, CV_32FC1, cv::Scalar(0.0f));
  floor.value.at<float>(1, 2) = 40.0f;
  floor.pixel = 0.25;
  const std::vector<Vec2> points{{0.1, 0.1}, {0.4, 0.3}, {0.74, 0.49}, {5.0, 5.0}};
  const std::vector<double> field = lambda_field(points, {}, 10.0, 0.25, floor);
  CHECK(field == std::vector<double>{10.0, 10.0, 40.0, 10.0});  // (5, 5) reads the nearest pixel (3, 1): no floor
  CHECK(largest_ring_lambda({{0.1, 0.1}, {0.6, 0.3}, {0.6, 0.1}}, {}, 10.0, 0.25, floor) == 40.0);
  CHECK(largest_ring_lambda({{0.1, 0.1}, {0.2, 0.1}, {0.2, 0.2}}, {}, 10.0, 0.25, floor) == 10.0);
  CHECK(lambda_field(points, {}, 10.0, 0.25, PixelMap{}) == std::vector<double>(4, 10.0));
  // The same floor kept on a box of the image, 0 outside it: the same values everywhere, in and out of the image.
  cv::Mat whole(30, 40, CV_32FC1, cv::Scalar(0.0f));
  cv::randu(whole(cv::Rect(11, 7, 9, 13)), 1.0f, 50.0f);
  PixelMap full, boxed;
  full.value = whole, full.pixel = boxed.pixel = 0.25;
  boxed.value = whole(cv::Rect(11, 7, 9, 13)).clone(), boxed.origin = {11, 7}, boxed.image = whole.size();
  for (double x = -0.6; x < 10.6; x += 0.0625)
    for (double y = -0.6; y < 8.1; y += 0.0625) REQUIRE(boxed.at(x, y) == full.at(x, y));
  // Far outside, or not finite: the nearest side pixel (NaN: the first), never an undefined conversion.
  const double huge = 1e300, inf = std::numeric_limits<double>::infinity();
  CHECK(full.at(huge, -huge) == full.at(10.0 - 1e-9, 0.0));
  CHECK(full.at(-inf, inf) == full.at(0.0, 7.5 - 1e-9));
  CHECK(boxed.at(std::nan(""), 1.0) == full.at(0.0, 1.0));
}

namespace {

// A body 120 x 30 px with a tooth 160 px long below it that noise has cut into diamonds one row apart, as a band 3 px
// wide whose zigzag sides (amplitude 1.5 px, period 8 px) cross: rows of 1, 3, 5, 6, 5, 3, 1 and 0 pixels, the
// first diamond touching the body. `gap_rows` empty rows between the diamonds (1: what the noise leaves).
cv::Mat beaded_tooth(int gap_rows) {
  cv::Mat mask(230, 160, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(20, 20, 120, 30)).setTo(255);
  const int runs[7][2] = {{80, 80}, {79, 81}, {78, 82}, {78, 83}, {79, 83}, {80, 82}, {81, 81}};
  for (int y = 50; y < 210;) {
    for (int k = 0; k < 7 && y < 210; ++k, ++y) mask(cv::Rect(runs[k][0], y, runs[k][1] - runs[k][0] + 1, 1)).setTo(255);
    y += gap_rows;
  }
  return mask;
}

}  // namespace

TEST_CASE("a band noise cut into beads one pixel apart is one thin part, and its gaps join the data", "[thin]") {
  const cv::Mat beads = beaded_tooth(1);
  const ThinParts parts = find_thin_parts(beads, 8.0);
  CHECK(parts.foreground == 1);
  REQUIRE_FALSE(parts.joined.empty());
  CHECK(parts.cut.empty());
  CHECK(cv::countNonZero(parts.joined & beads) == 0);  // gaps only: every joined pixel was background
  // Beads on rows 50-56, 58-64, ...: every empty row between two of them is bridged.
  for (int y = 57; y < 205; y += 8) CHECK(cv::countNonZero(parts.joined(cv::Rect(78, y, 6, 1))) > 0);
  CHECK(floor_at(parts, 80, 65) == Approx(floor_at(parts, 80, 61)));  // a gap has its part's floor
  // Two rows apart, the beads are specks, each shorter than four widths: no part, nothing joined.
  const ThinParts apart = find_thin_parts(beaded_tooth(2), 8.0);
  CHECK(apart.foreground == 0);
  CHECK(apart.joined.empty());
  // The background's rule is the same: the inverted mask's crack has the same gaps, which the data loses.
  const ThinParts inverted = find_thin_parts(~beads, 8.0);
  CHECK(inverted.background == 1);
  REQUIRE_FALSE(inverted.cut.empty());
  CHECK(cv::countNonZero(inverted.cut != parts.joined) == 0);
}

TEST_CASE("beads join the same inside nested rings, whose pieces' boxes add up to more than the image", "[thin]") {
  // 21 nested rectangular rings 1 px wide (thin parts themselves) around the beaded tooth: the pieces' boxes cover
  // the image many times over (the pieces are read run by run, and each one's mask is made on its box only).
  const cv::Mat tooth = beaded_tooth(1);
  cv::Mat nested(600, 600, CV_8UC1, cv::Scalar(0));
  for (int k = 0; k <= 20; ++k)
    cv::rectangle(nested, cv::Rect(4 * k + 2, 4 * k + 2, 596 - 8 * k - 4, 596 - 8 * k - 4), cv::Scalar(255), 1);
  const cv::Rect at(220, 185, tooth.cols, tooth.rows);
  tooth.copyTo(nested(at));
  const ThinParts alone = find_thin_parts(tooth, 8.0), within = find_thin_parts(nested, 8.0);
  CHECK(within.foreground == alone.foreground + 21);
  REQUIRE_FALSE(within.joined.empty());
  CHECK(cv::countNonZero(within.joined(at) != alone.joined) == 0);
  CHECK(cv::countNonZero(within.joined) == cv::countNonZero(alone.joined));  // the rings have no gaps
}

TEST_CASE("smooth() keeps a beaded band as one band joined to its body", "[thin][model]") {
  Options options;
  options.radius_px = 8.0;
  const Result ours = smooth(beaded_tooth(1), options);
  cv::Mat labels;
  CHECK(cv::connectedComponents(ours.mask, labels, 8) == 2);  // the background and one component
  // Along the tooth's middle column (x = 80 to 81), nearly every row inside: one straight band, not beads.
  int inside = 0;
  for (int y = 52; y < 205; ++y) inside += ours.mask.at<unsigned char>(y, 80) || ours.mask.at<unsigned char>(y, 81);
  CHECK(inside >= 150);
  // Without thin parts the diamonds, each narrower than the radius, go.
  Options without = options;
  without.keep_thin = false;
  CHECK(cv::countNonZero(smooth(beaded_tooth(1), without).mask(cv::Rect(70, 70, 20, 130))) == 0);
}

TEST_CASE("objects a pixel apart are not joined: only beads, narrow pieces touching no body, are", "[thin]") {
  // Two disks one pixel apart, at a radius where both are bodies and where both are small kept blobs.
  cv::Mat disks(60, 100, CV_8UC1, cv::Scalar(0));
  cv::circle(disks, {30, 30}, 12, cv::Scalar(255), cv::FILLED);
  cv::circle(disks, {56, 30}, 12, cv::Scalar(255), cv::FILLED);  // columns 18..42 and 44..68: a one-pixel gap
  REQUIRE(disks.at<unsigned char>(30, 43) == 0);
  for (double radius : {2.0, 4.0, 8.0}) {
    const ThinParts parts = find_thin_parts(disks, radius);
    CHECK(parts.joined.empty());
    CHECK(parts.cut.empty());
  }
  // Two small squares (nuclei of 7 x 7 px) diagonally a pixel apart, at R 2 px: the opening keeps both.
  cv::Mat squares(30, 30, CV_8UC1, cv::Scalar(0));
  squares(cv::Rect(5, 5, 7, 7)).setTo(255);
  squares(cv::Rect(13, 13, 7, 7)).setTo(255);
  CHECK(find_thin_parts(squares, 2.0).joined.empty());
  Options options;
  options.radius_px = 2.0;
  cv::Mat labels;
  CHECK(cv::connectedComponents(smooth(squares, options).mask, labels, 8) == 3);
}

TEST_CASE("each of the bead rules holds on its own: no join beside what the opening kept, none of pixel chains",
          "[thin]") {
  // Two bodies with a stub 5 px wide (narrow at R 8, and holding a 3 x 3 square) pointing at each other, their tips
  // a pixel apart: the stubs touch what the opening kept of their bodies, so they are not beads. (The lower stub
  // points up: its tip, which holds the square, comes before its root in raster order.)
  cv::Mat stubs(130, 60, CV_8UC1, cv::Scalar(0));
  stubs(cv::Rect(10, 5, 40, 40)).setTo(255);   // rows 5..44
  stubs(cv::Rect(28, 45, 5, 20)).setTo(255);   // rows 45..64
  stubs(cv::Rect(28, 66, 5, 20)).setTo(255);   // rows 66..85: row 65 empty
  stubs(cv::Rect(10, 86, 40, 40)).setTo(255);  // rows 86..125
  CHECK(find_thin_parts(stubs, 8.0).joined.empty());
  // Two lines one pixel wide, touching nothing, in a row with a one-pixel gap: too thin to hold the square.
  cv::Mat lines(20, 100, CV_8UC1, cv::Scalar(0));
  lines(cv::Rect(10, 10, 39, 1)).setTo(255);  // columns 10..48
  lines(cv::Rect(50, 10, 40, 1)).setTo(255);  // columns 50..89: column 49 empty
  CHECK(find_thin_parts(lines, 8.0).joined.empty());
}

TEST_CASE("the thin parts of a mask's transpose are the transpose of its thin parts", "[thin]") {
  // smooth() solves a square mask in whichever orientation compares smaller, so the parts must not depend on it.
  // Random disks and lines at R 3 and 5 px, where OpenCV's 5 px ellipse alone made 399 of 400 such masks differ.
  const auto transposed = [](const cv::Mat& m) {
    cv::Mat t;
    if (!m.empty()) cv::transpose(m, t);
    return t;
  };
  const auto same = [](const cv::Mat& a, const cv::Mat& b) {
    return a.empty() == b.empty() && (a.empty() || cv::countNonZero(a != b) == 0);
  };
  // The geodesic diameter's sweeps started from the first pixel in row order and broke ties by index: 8 of 800
  // such masks still differed after the ellipse was made symmetric.
  int with_parts = 0;
  for (unsigned seed = 0; seed < 100; ++seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> at(0, 95);
    const auto next = [&] { return at(random); };  // one draw per statement: argument order is unspecified
    cv::Mat mask(96, 96, CV_8UC1, cv::Scalar(0));
    for (int k = 0; k < 6; ++k) {
      const int x = next(), y = next(), radius = 4 + next() % 12;
      cv::circle(mask, {x, y}, radius, 255, cv::FILLED);
    }
    for (int k = 0; k < 4; ++k) {
      const int x0 = next(), y0 = next(), x1 = next(), y1 = next(), thickness = 1 + next() % 3;
      cv::line(mask, {x0, y0}, {x1, y1}, 255, thickness);
    }
    const double radius_px = seed % 2 == 0 ? 3.0 : 5.0;
    const ThinParts parts = find_thin_parts(mask, radius_px);
    const ThinParts of_transpose = find_thin_parts(transposed(mask), radius_px);
    INFO("seed " << seed);
    CHECK(parts.foreground == of_transpose.foreground);
    CHECK(parts.background == of_transpose.background);
    CHECK(same(whole_floor(parts), transposed(whole_floor(of_transpose))));
    CHECK(same(parts.joined, transposed(of_transpose.joined)));
    CHECK(same(parts.cut, transposed(of_transpose.cut)));
    with_parts += parts.foreground + parts.background > 0;
  }
  CHECK(with_parts >= 20);  // the masks do have thin parts to compare
}
