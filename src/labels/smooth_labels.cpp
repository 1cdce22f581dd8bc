#include <curvesmooth/errors.hpp>
#include <curvesmooth/labels.hpp>

#include "model/auto_radius.hpp"
#include "critical_radius.hpp"
#include "first_exception.hpp"
#include "labels/partition_contours.hpp"
#include "labels/smooth_crop.hpp"
#include "pixel_budget.hpp"
#include "seconds_since.hpp"
#include "thread_scope.hpp"
#include "union_find.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <omp.h>

namespace curvesmooth {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct LabelBox {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1;  // inclusive
  int pixels = 0;
};

void check_input(const cv::Mat& labels, const LabelOptions& options) {
  validate(options.smoothing);
  if (labels.empty()) throw InvalidInput("label image is empty");
  check_pixel_budget(options.smoothing, labels.cols, labels.rows);
  const int depth = labels.depth();
  if (labels.channels() != 1 || (depth != CV_8U && depth != CV_16U && depth != CV_32S))
    throw InvalidInput("label image must be single-channel 8- or 16-bit unsigned or 32-bit signed, got " +
                       cv::typeToString(labels.type()));
  if (!(options.margin_radii >= 0.0) || !std::isfinite(options.margin_radii))
    throw InvalidInput("margin_radii must be finite and >= 0, got " + std::to_string(options.margin_radii));
  const int bg = options.background_label;
  if ((depth == CV_8U && (bg < 0 || bg > 255)) || (depth == CV_16U && (bg < 0 || bg > 65535)))
    throw InvalidInput("background label " + std::to_string(bg) + " does not fit the image's " +
                       (depth == CV_8U ? "8" : "16") + "-bit type");
}

// Bounding box and pixel count of every label, in one pass over the image.
std::unordered_map<int, LabelBox> label_boxes(const cv::Mat& labels, int background) {
  std::unordered_map<int, LabelBox> boxes;
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    int c = 0;
    while (c < labels.cols) {
      const int label = row[c];
      int end = c + 1;
      while (end < labels.cols && row[end] == label) ++end;  // one map look-up per run
      if (label != background) {
        LabelBox& box = boxes[label];
        box.x0 = std::min(box.x0, c);
        box.x1 = std::max(box.x1, end - 1);
        box.y0 = std::min(box.y0, r);
        box.y1 = std::max(box.y1, r);
        box.pixels += end - c;
      }
      c = end;
    }
  }
  return boxes;
}

// The groups of touching labels, as a group number per label index (into the sorted `ids`), numbered in the order
// of their smallest label: a union-find over the labels, joined wherever two different labels are 4-neighbours.
std::vector<int> touching_groups(const cv::Mat& labels, int background, const std::vector<int>& ids, int& count) {
  UnionFind groups(static_cast<int>(ids.size()));
  const auto index = [&](int id) { return static_cast<int>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin()); };
  const auto join = [&](int a, int b) {
    if (a != b && a != background && b != background) groups.join(index(a), index(b));
  };
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    const int* below = r + 1 < labels.rows ? labels.ptr<int>(r + 1) : nullptr;
    for (int c = 0; c < labels.cols; ++c) {
      if (c + 1 < labels.cols) join(row[c], row[c + 1]);
      if (below) join(row[c], below[c]);
    }
  }
  return groups.numbered(count);
}

}  // namespace

LabelResult smooth_labels(const cv::Mat& labels, const LabelOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ThreadScope threads(options.smoothing.threads);  // the labels' tasks and each crop's loops
  check_input(labels, options);
  const int width = labels.cols, height = labels.rows;
  const int background = options.background_label;
  cv::Mat input;
  labels.convertTo(input, CV_32S);

  LabelResult result;
  result.width = width;
  result.height = height;
  result.background_label = background;
  result.background_rule = options.background_rule;
  result.lambda = effective_lambda(options.smoothing, width, height);
  if (reads_radius(options.smoothing)) {  // one radius for the whole image, read from the union of the labels
    SmoothReport estimate;
    result.lambda = model_lambda(result.lambda, options.smoothing, input != background, estimate);
  }
  const double pixel = 1.0 / std::max(width, height);
  const double radius_px = critical_radius_px(result.lambda, pixel);
  const double margin_real = std::ceil(options.margin_radii * radius_px) + 2.0;
  const int margin = static_cast<int>(std::min<double>(margin_real, std::max(width, height)));

  const std::unordered_map<int, LabelBox> boxes = label_boxes(input, background);
  std::vector<int> ids;
  ids.reserve(boxes.size());
  for (const auto& entry : boxes) ids.push_back(entry.first);
  std::sort(ids.begin(), ids.end());
  const int count = static_cast<int>(ids.size());

  // Smooth each label on its own crop, in parallel: the cost is the sum over labels of their meshes,
  // which the adaptive loop keeps proportional to their boundary lengths. The background's own level set
  // (BackgroundRule::OwnLevelSet) is one task as large as all the labels together (its boundary is theirs). With
  // solver threads to spare it runs first, on all of them; with one solver thread it is the loop's first task, on one
  // thread while the others take the labels (measured: 28 of 42 s on 2500 labels, 1000 x 1000 px).
  const bool own_background = options.background_rule == BackgroundRule::OwnLevelSet;
  const bool by_groups = options.background_rule == BackgroundRule::TouchingGroups;
  // The groups of two or more touching labels, smoothed as one region each (BackgroundRule::TouchingGroups).
  int group_count = 0;
  const std::vector<int> group_of = by_groups ? touching_groups(input, background, ids, group_count) : std::vector<int>();
  std::vector<std::vector<int>> members(group_count);
  for (int n = 0; n < static_cast<int>(group_of.size()); ++n) members[group_of[n]].push_back(n);
  std::vector<int> joint_groups;  // the groups of two or more
  for (int g = 0; g < group_count; ++g)
    if (members[g].size() > 1) joint_groups.push_back(g);
  const int joint_count = static_cast<int>(joint_groups.size());
  std::stable_sort(joint_groups.begin(), joint_groups.end(),
                   [&](int a, int b) { return members[a].size() > members[b].size(); });  // larger tasks first
  std::vector<cv::Mat> phi_group(joint_count);
  std::vector<cv::Rect> group_crop(joint_count);
  auto crop_of = [&](cv::Rect box) {
    return cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
           cv::Rect(0, 0, width, height);
  };
  auto box_of = [&](int n) {
    const LabelBox& box = boxes.at(ids[n]);
    return cv::Rect(box.x0, box.y0, box.x1 - box.x0 + 1, box.y1 - box.y0 + 1);
  };
  const int solver_threads = options.smoothing.threads > 0 ? options.smoothing.threads : omp_get_max_threads();
  const bool background_first = own_background && solver_threads > 1;
  const bool background_task = own_background && !background_first;
  result.per_label.resize(count);
  std::vector<cv::Mat> phi(count);
  cv::Mat phi_background;
  auto smooth_background = [&] {
    phi_background = smooth_crop(input == background, pixel, result.lambda, options.smoothing).phi;
  };
  if (background_first) smooth_background();
  FirstException failure;
  // The tasks: the background's own level set when it is one, then the groups (the larger tasks first, so that
  // none is left for the end), then the labels.
  const int first_group = background_task ? 1 : 0, first_label = first_group + joint_count;
  const int tasks = first_label + count;
#pragma omp parallel for schedule(dynamic, 1)
  for (int task = 0; task < tasks; ++task)
    failure.run([&] {
      if (task < first_group) {
        smooth_background();
        return;
      }
      if (task < first_label) {  // a group of touching labels, as one region
        const int j = task - first_group;
        const std::vector<int>& group = members[joint_groups[j]];
        cv::Rect box = box_of(group[0]);
        for (const int k : group) box |= box_of(k);
        const cv::Rect crop = crop_of(box);
        cv::Mat binary(crop.size(), CV_8UC1, cv::Scalar(0));
        for (const int k : group) {  // each label on its own box, so that the masks cost the boxes' areas
          const cv::Rect own = box_of(k);
          binary(own - crop.tl()).setTo(255, input(own) == ids[k]);
        }
        phi_group[j] = smooth_crop(binary, pixel, result.lambda, options.smoothing).phi;
        group_crop[j] = crop;
        return;
      }
      const int n = task - first_label;
      const LabelBox& box = boxes.at(ids[n]);
      const cv::Rect crop = crop_of(box_of(n));
      const cv::Mat binary = input(crop) == ids[n];
      CropLevelSet level_set = smooth_crop(binary, pixel, result.lambda, options.smoothing);
      phi[n] = level_set.phi;
      LabelStats& stats = result.per_label[n];
      stats.label = ids[n];
      stats.input_pixels = box.pixels;
      stats.crop = crop;
      stats.report = std::move(level_set.report);
    });
  failure.rethrow();

  // Reassembly as a partition. Per pixel: the smallest phi (m1), whose it is (winner: index into ids,
  // `count` = background), and the second smallest (m2). Labels are visited in increasing order with a
  // strict comparison, so an exact tie goes to the smaller id. Outside every crop a label's phi is
  // +infinity.
  const int background_index = count;
  cv::Mat m1(height, width, CV_64FC1, cv::Scalar(kInfinity)), m2 = m1.clone();
  cv::Mat winner(height, width, CV_32SC1, cv::Scalar(background_index));
  for (int n = 0; n < count; ++n) {
    const cv::Rect& crop = result.per_label[n].crop;
    for (int r = 0; r < crop.height; ++r) {
      const double* value = phi[n].ptr<double>(r);
      double* first = m1.ptr<double>(crop.y + r) + crop.x;
      double* second = m2.ptr<double>(crop.y + r) + crop.x;
      int* who = winner.ptr<int>(crop.y + r) + crop.x;
      for (int c = 0; c < crop.width; ++c) {
        if (value[c] < first[c]) {
          second[c] = first[c];
          first[c] = value[c];
          who[c] = n;
        } else if (value[c] < second[c]) {
          second[c] = value[c];
        }
      }
    }
  }
  // The background is one more candidate: its own smoothed level set (a tie goes to the label), or -min over the
  // level sets of the groups of touching labels (a lone label's is its own), or -min_k phi_k. With those two it
  // wins ties, so that where no labels touch it wins exactly where every label's phi >= 0, as in the binary case.
  if (by_groups) {
    phi_background = cv::Mat(height, width, CV_64FC1, cv::Scalar(kInfinity));
    auto take_min = [&](const cv::Mat& values, const cv::Rect& crop) {
      cv::Mat target = phi_background(crop);
      cv::min(target, values, target);
    };
    for (int n = 0; n < count; ++n)
      if (members[group_of[n]].size() == 1) take_min(phi[n], result.per_label[n].crop);
    for (int j = 0; j < joint_count; ++j) {
      take_min(phi_group[j], group_crop[j]);
      phi_group[j].release();
    }
    phi_background = -phi_background;
  }
  for (int r = 0; r < height; ++r) {
    double* first = m1.ptr<double>(r);
    double* second = m2.ptr<double>(r);
    int* who = winner.ptr<int>(r);
    const double* given = own_background || by_groups ? phi_background.ptr<double>(r) : nullptr;
    for (int c = 0; c < width; ++c) {
      const double value = given ? given[c] : -first[c];
      if (own_background ? value < first[c] : value <= first[c]) {
        second[c] = first[c];
        first[c] = value;
        who[c] = background_index;
      } else if (value < second[c]) {
        second[c] = value;
      }
    }
  }
  cv::Mat output(height, width, CV_32SC1);
  std::vector<int> output_pixels(count, 0);
  for (int r = 0; r < height; ++r) {
    const int* who = winner.ptr<int>(r);
    int* out = output.ptr<int>(r);
    for (int c = 0; c < width; ++c) {
      if (who[c] == background_index) {
        out[c] = background;
      } else {
        out[c] = ids[who[c]];
        ++output_pixels[who[c]];
      }
    }
  }
  for (int n = 0; n < count; ++n) result.per_label[n].output_pixels = output_pixels[n];
  output.convertTo(result.labels, labels.depth());

  // Contours of the partition: label k's region is {d_k < 0}, d_k = phi_k - min over the other
  // candidates (background included) = phi_k - (k wins ? m2 : m1). Two labels that only compete with
  // each other have d_a = -d_b, so they share their boundary exactly.
  std::vector<std::vector<Contour>> per_label_contours(count);
#pragma omp parallel for schedule(dynamic, 1)
  for (int n = 0; n < count; ++n) {
    if (output_pixels[n] == 0) continue;
    const cv::Rect& crop = result.per_label[n].crop;
    cv::Mat d(crop.size(), CV_64FC1);
    const double clamp = 4.0;  // normalized units; the image is 1 long, so this only tames infinities
    for (int r = 0; r < crop.height; ++r) {
      const double* value = phi[n].ptr<double>(r);
      const double* first = m1.ptr<double>(crop.y + r) + crop.x;
      const double* second = m2.ptr<double>(crop.y + r) + crop.x;
      const int* who = winner.ptr<int>(crop.y + r) + crop.x;
      double* out = d.ptr<double>(r);
      for (int c = 0; c < crop.width; ++c) {
        const double other = who[c] == n ? second[c] : first[c];
        out[c] = std::clamp(value[c] - other, -clamp, clamp);
      }
    }
    per_label_contours[n] = field_contours(d, crop.tl());
  }
  for (int n = 0; n < count; ++n) {
    const int offset = static_cast<int>(result.contours.size());
    for (Contour& contour : per_label_contours[n]) {
      if (contour.parent >= 0) contour.parent += offset;
      result.contours.push_back(LabelContour{std::move(contour), ids[n]});
    }
  }
  result.seconds = seconds_since(start);
  return result;
}

LabelResult smooth_labels(const cv::Mat& labels, const Options& options) {
  LabelOptions label_options;
  label_options.smoothing = options;
  return smooth_labels(labels, label_options);
}

}  // namespace curvesmooth
