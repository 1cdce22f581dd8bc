#include "run_job.hpp"

#include "georeference.hpp"
#include "image_codecs.hpp"
#include "messages.hpp"
#include "read_image.hpp"

#include <curvesmooth/component_counts.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <vector>

namespace curvesmooth::cli {

namespace {

std::string encode_png_or_other(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  const std::string extension = lower(path.extension().string());
  try {
    if (!encode_image(extension, image, bytes)) throw Failure{kFailed, path.string() + ": cannot encode the image"};
  } catch (const CodecPluginMissing& e) {
    throw Failure{kBadInput, path.string() + ": " + e.what()};
  }
  return std::string(bytes.begin(), bytes.end());
}

// A mask or label image output: a GeoTIFF with the input's georeference when there is one and the output is
// a TIFF, so that the result stays where the input was on the map; else in the format the name asks for.
std::string encode_output(const fs::path& path, const cv::Mat& image, const std::optional<Georeference>& geo) {
  const std::string extension = lower(path.extension().string());
  if (geo && (extension == ".tif" || extension == ".tiff")) {
    try {
      return encode_geotiff(image, *geo);
    } catch (const std::exception& e) {
      throw Failure{kFailed, path.string() + ": " + e.what()};
    }
  }
  return encode_png_or_other(path, image);
}

std::size_t vertex_count(const std::vector<curvesmooth::Contour>& contours) {
  std::size_t total = 0;
  for (const curvesmooth::Contour& contour : contours) total += contour.points.size();
  return total;
}

bool is_two_valued(const cv::Mat& image) {
  if (image.channels() != 1) return false;
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(image, &lo, &hi);
  return cv::countNonZero(image == lo) + cv::countNonZero(image == hi) == static_cast<int>(image.total());
}

// The number of distinct values of a single-channel integer image that looks like a label image
// (more than two values, and flat: at least 90 % of horizontal neighbours equal, which a grey photo
// is not), else 0. Thresholding such an image between ids makes labels vanish (issue 17). Read in
// the image's own type: 8- and 16-bit values counted in a histogram, 32-bit ones sorted (a sort of
// a 4 Mpx mask took 0.03 s of every job).
template <typename Value>
int label_like_values_of(const cv::Mat& image) {
  std::size_t equal = 0;
  for (int r = 0; r < image.rows; ++r) {
    const Value* row = image.ptr<Value>(r);
    for (int c = 1; c < image.cols; ++c) equal += row[c] == row[c - 1];
  }
  if (equal < 0.9 * image.rows * (image.cols - 1)) return 0;
  int distinct = 0;
  if constexpr (sizeof(Value) <= 2) {
    std::vector<char> seen(std::size_t{1} << (8 * sizeof(Value)), 0);
    for (int r = 0; r < image.rows; ++r) {
      const Value* row = image.ptr<Value>(r);
      for (int c = 0; c < image.cols; ++c) seen[row[c]] = 1;
    }
    for (const char s : seen) distinct += s;
  } else {
    std::vector<Value> values;
    values.reserve(image.total());
    for (int r = 0; r < image.rows; ++r) values.insert(values.end(), image.ptr<Value>(r), image.ptr<Value>(r) + image.cols);
    std::sort(values.begin(), values.end());
    distinct = static_cast<int>(std::unique(values.begin(), values.end()) - values.begin());
  }
  return distinct > 2 ? distinct : 0;
}

int label_like_values(const cv::Mat& image) {
  if (image.channels() != 1 || image.cols < 2) return 0;
  switch (image.depth()) {
    case CV_8U: return label_like_values_of<std::uint8_t>(image);
    case CV_16U: return label_like_values_of<std::uint16_t>(image);
    case CV_32S: return label_like_values_of<std::int32_t>(image);
    default: return 0;
  }
}

// One warning line for each option the library applied at another value than asked (issue 17:
// --polish 10 ran as 6 and --data-sigma 3 as 1, silently). The stats keep both values.
void warn_if_clamped(const Job& job, const Settings& settings, const curvesmooth::SmoothReport& report) {
  if (report.stop == curvesmooth::StopReason::Trivial) return;  // nothing was polished or blurred
  if (settings.polish_given && report.polish_px != settings.options.polish_px)
    print_warning(job.input + ": --polish " + number(settings.options.polish_px) + ": used " +
                  number(report.polish_px) + " px (scaled with images above 512 px, at most 1.5 x the radius)");
  if (settings.data_sigma_given && report.data_sigma_px != settings.options.data_sigma_px)
    print_warning(job.input + ": --data-sigma " + number(settings.options.data_sigma_px) + ": used " +
                  number(report.data_sigma_px) + " px (at most a quarter of the radius)");
}

// Whether the format of `path` writes and reads back a single-channel image of `depth` unchanged.
// Asked of OpenCV itself (a 1 x 1 round trip), since which depths its writers keep is not public.
bool format_keeps(const fs::path& path, int depth) {
  const double value = depth == CV_8U ? 200 : depth == CV_16U ? 40000 : -70000;
  const cv::Mat probe(1, 1, CV_MAKETYPE(depth, 1), cv::Scalar(value));
  try {
    std::vector<unsigned char> bytes;
    if (!encode_image(lower(path.extension().string()), probe, bytes)) return false;
    const cv::Mat back = decode_image(bytes);
    return back.type() == probe.type() && cv::norm(back, probe, cv::NORM_INF) == 0.0;
  } catch (const cv::Exception&) {
    return false;
  }
}

// The depth the label image is written in: the input's when the output format keeps it, else a
// narrower one the format keeps that holds every id. Never a silent clip: PNG used to turn 32-bit
// ids into 8-bit ones, merging labels (issue 18). Checked before the smoothing.
int label_output_depth(const Job& job, const cv::Mat& labels) {
  const int depth = labels.depth();
  if (format_keeps(job.output, depth)) return depth;
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(labels, &lo, &hi);
  for (const int narrower : {CV_16U, CV_8U}) {
    const double top = narrower == CV_8U ? 255.0 : 65535.0;
    if (narrower < depth && lo >= 0.0 && hi <= top && format_keeps(job.output, narrower)) return narrower;
  }
  throw Failure{kBadUsage, job.output.string() + ": labels need " + (depth == CV_32S ? "32" : "16") +
                               "-bit output: use .tif (ids " + std::to_string(static_cast<long long>(lo)) + " to " +
                               std::to_string(static_cast<long long>(hi)) + " do not fit " +
                               lower(job.output.extension().string()) + ")"};
}

// The image an overlay is drawn on: the input, or --overlay-on's image, which must have the input's size.
cv::Mat overlay_background(const Job& job, const Settings& settings, const cv::Mat& input) {
  if (job.overlay_on.empty()) return input;
  const cv::Mat image = read_image(job.overlay_on.string(), settings.options.max_pixels);
  if (image.size() != input.size())
    throw Failure{kBadInput, job.overlay_on.string() + ": --overlay-on image is " + std::to_string(image.cols) + " x " +
                                 std::to_string(image.rows) + ", the input " + job.input + " is " +
                                 std::to_string(input.cols) + " x " + std::to_string(input.rows)};
  return image;
}

// labelme's imagePath: the input relative to the JSON file's folder (labelme opens it from there).
std::string labelme_image_path(const Job& job) {
  const fs::path folder = job.labelme.parent_path().empty() ? fs::path(".") : job.labelme.parent_path();
  std::error_code error;
  const fs::path relative = fs::relative(fs::absolute(job.input, error), fs::absolute(folder, error), error);
  return error || relative.empty() ? fs::path(job.input).filename().string() : relative.generic_string();
}

// Whether the job writes COCO: its own file, or its part of the folder's dataset.
bool writes_coco(const Job& job) { return !job.coco.empty() || job.coco_image_id > 0; }

// The labelme options of the job: the image path labelme opens, the contours' precision.
curvesmooth::LabelmeOptions labelme_options(const Job& job, const Settings& settings) {
  curvesmooth::LabelmeOptions options;
  options.image_path = labelme_image_path(job);
  options.precision = settings.precision;
  return options;
}

// The COCO options of the job: its image's file name and id, the contours' precision.
curvesmooth::CocoOptions coco_options(const Job& job, const Settings& settings) {
  curvesmooth::CocoOptions options;
  options.file_name = fs::path(job.input).filename().string();
  options.image_id = job.coco_image_id > 0 ? job.coco_image_id : 1;
  options.precision = settings.precision;
  return options;
}

// What --verbose adds to the summary line: the radius and where it came from, the thin parts, the polish and
// the mesh (issue 14: the chosen values and the estimate, as the stats give them).
std::string model_summary(const curvesmooth::SmoothReport& report) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << "radius " << report.radius_px << " px";
  if (report.radius_auto)
    out << " (read from the mask: boundary wiggle " << report.noise_boundary_px << " px, largest speck "
        << report.noise_speck_px << " px)";
  out << ", " << report.thin_parts << " thin parts kept, " << report.specks_cleared << " isolated specks cleared, polish " << report.polish_px << " px, data sigma "
      << report.data_sigma_px << " px, " << report.vertices << " vertices in " << report.cycles.size() << " cycles";
  // Near-critical blobs, lobes and gaps the last solve left flat at 0, each decided whole (docs/SPEC.md section 5).
  if (!report.cycles.empty() && report.cycles.back().zero_plateaus > 0)
    out << ", " << report.cycles.back().zero_plateaus << " plateaus at zero decided";
  return out.str();
}

// Per-cycle progress lines (issue 17): one file can take minutes, and silence looks like a hang.
constexpr double kProgressAfterSeconds = 2.0;

curvesmooth::Options with_progress(const Job& job, const Settings& settings) {
  curvesmooth::Options options = settings.options;
  if (settings.progress == 0) return options;
  const auto start = std::chrono::steady_clock::now();
  auto cycle = std::make_shared<int>(0);
  const bool always = settings.progress == 2;
  options.on_cycle = [input = job.input, start, cycle, always](const curvesmooth::CycleStats& stats) {
    ++*cycle;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!always && seconds < kProgressAfterSeconds) return;
    std::ostringstream line;
    line << input << ": cycle " << *cycle << ": " << stats.vertices << " vertices, " << stats.steps
         << " steps, gap " << stats.gap << ", " << std::fixed;
    line.precision(1);
    line << seconds << " s";
    print_note(line.str());
  };
  return options;
}

// Label mode (--labels, issue 7): each label smoothed on its own and reassembled as a partition.
Outcome run_label_job(const Job& job, const Settings& settings, const cv::Mat& image, const cv::Mat& background,
                      const std::optional<Georeference>& geo) {
  const int depth = image.depth();
  if (image.channels() != 1 || (depth != CV_8U && depth != CV_16U && depth != CV_32S))
    throw Failure{kBadInput, job.input + ": --labels needs a single-channel 8-, 16- or 32-bit integer label image"};
  const int output_depth = job.output.empty() ? depth : label_output_depth(job, image);
  curvesmooth::LabelOptions options;
  options.smoothing = settings.options;
  options.background_label = settings.background_label;
  options.background_rule = settings.background_rule;
  curvesmooth::LabelResult result;
  try {
    result = curvesmooth::smooth_labels(image, options);
    // One set of rings: edges two labels share stay shared.
    if (settings.simplify_px > 0.0) result = curvesmooth::simplify(result, settings.simplify_px);
  } catch (const curvesmooth::InvalidInput& e) {
    throw Failure{kBadInput, job.input + ": " + e.what()};
  } catch (const std::bad_alloc&) {
    throw Failure{kFailed, job.input + ": smoothing failed: out of memory"};
  } catch (const std::exception& e) {
    throw Failure{kFailed, job.input + ": smoothing failed: " + e.what()};
  }
  std::vector<curvesmooth::PendingFile> files;
  if (!job.output.empty()) {
    cv::Mat labels_out = result.labels;
    if (output_depth != labels_out.depth()) labels_out.convertTo(labels_out, output_depth);  // every id fits
    files.push_back({job.output.string(), encode_output(job.output, labels_out, geo)});
  }
  if (!job.overlay.empty()) {
    curvesmooth::OverlayStyle style;
    style.scale = settings.overlay_scale;
    style.thickness_px = std::max(1, settings.overlay_scale / 2);
    style.image_gain = 0.45;
    style.input_colour = cv::Scalar(110, 110, 110);  // grey: the colours belong to the labels
    files.push_back({job.overlay.string(),
                     encode_png_or_other(job.overlay, curvesmooth::draw_label_overlay(background, image, result, style))});
  }
  if (!job.contours.empty()) {
    std::vector<curvesmooth::Contour> plain;  // SVG has no label field: the rings as they are
    for (const curvesmooth::LabelContour& c : result.contours) plain.push_back(c.contour);
    // --world: GeoJSON in map coordinates, rounded at the same fraction of a pixel.
    curvesmooth::LabelResult world;
    if (settings.world) {
      world = result;
      for (curvesmooth::LabelContour& c : world.contours)
        for (curvesmooth::Point2& p : c.contour.points) p = world_point(*geo, p);
    }
    const int precision = settings.precision;
    for (const ContourFile& file : job.contours)
      files.push_back(
          {file.path.string(),
           file.format == curvesmooth::ContourFormat::Json ? curvesmooth::label_contours_to_json(result, precision)
           : file.format == curvesmooth::ContourFormat::GeoJson
               ? (settings.world ? with_crs(curvesmooth::label_contours_to_geojson(
                                                world, world_precision(*geo, precision)),
                                            *geo)
                                 : curvesmooth::label_contours_to_geojson(result, precision))
               : curvesmooth::contours_to_svg(plain, image.cols, image.rows, precision)});
  }
  std::string coco;
  if (writes_coco(job)) coco = curvesmooth::labels_to_coco(result, coco_options(job, settings));
  if (!job.coco.empty()) files.push_back({job.coco.string(), coco + "\n"});
  if (!job.labelme.empty())
    files.push_back({job.labelme.string(), curvesmooth::labels_to_labelme(result, labelme_options(job, settings)) + "\n"});
  if (!job.stats.empty()) {
    nlohmann::ordered_json stats = nlohmann::ordered_json::parse(curvesmooth::label_stats_to_json(result));
    stats["input"] = job.input;
    files.push_back({job.stats.string(), stats.dump(1) + "\n"});
  }
  try {
    curvesmooth::write_files_atomically(files);
  } catch (const curvesmooth::IoError& e) {
    throw Failure{kFailed, e.what()};
  }
  int survivors = 0;
  for (const curvesmooth::LabelStats& stats : result.per_label) survivors += stats.output_pixels > 0;
  std::ostringstream summary;
  summary << job.input << ": " << survivors << " of " << result.per_label.size() << " labels, "
          << result.contours.size() << " contours, " << std::fixed;
  summary.precision(2);
  summary << result.seconds << " s";
  return {kOk, summary.str(), job.coco_image_id > 0 ? coco : std::string()};
}

}  // namespace

Outcome run_job(const Job& job, const Settings& settings) {
  Outcome outcome;
  try {
    const cv::Mat image = read_image(job.input, settings.options.max_pixels);
    const std::optional<Georeference> geo = read_georeference(job.input);
    if (settings.world && !geo)
      throw Failure{kBadInput, job.input + ": no georeference (GeoTIFF model tags) for --world"};
    // --overlay-on's image is read and its size checked before the work.
    const cv::Mat background = job.overlay.empty() ? cv::Mat() : overlay_background(job, settings, image);
    if (settings.labels) return run_label_job(job, settings, image, background, geo);
    const int non_finite = curvesmooth::count_non_finite(image);
    if (non_finite > 0)
      print_warning(job.input + ": " + std::to_string(non_finite) +
                    " non-finite pixels (NaN or inf): left out of the threshold, taken as background");
    if (!settings.threshold_given)
      if (const int values = label_like_values(image))
        print_warning(job.input + ": looks like a label image: " + std::to_string(values) +
                      " distinct values; use --labels");
    cv::Mat mask;
    try {
      mask = curvesmooth::threshold_image(image, settings.threshold);
    } catch (const curvesmooth::Error& e) {
      throw Failure{kBadInput, job.input + ": " + e.what()};
    }
    curvesmooth::Result result;
    try {
      result = curvesmooth::smooth(mask, with_progress(job, settings));
    } catch (const std::bad_alloc&) {
      throw Failure{kFailed, job.input + ": smoothing failed: out of memory"};
    } catch (const std::exception& e) {
      throw Failure{kFailed, job.input + ": smoothing failed: " + e.what()};
    }
    if (settings.simplify_px > 0.0) result.contours = curvesmooth::simplify(result.contours, settings.simplify_px);

    warn_if_clamped(job, settings, result.report);
    const ComponentCounts counts = count_components(mask, result.mask);
    std::vector<curvesmooth::PendingFile> files;
    if (!job.output.empty()) files.push_back({job.output.string(), encode_output(job.output, result.mask, geo)});
    if (!job.overlay.empty()) {
      curvesmooth::OverlayStyle style;
      style.scale = settings.overlay_scale;
      style.thickness_px = std::max(1, settings.overlay_scale / 2);
      if (is_two_valued(background)) style.image_gain = 0.45;  // lines stand out better on a grey mask
      const cv::Mat overlay = curvesmooth::draw_overlay(background, curvesmooth::mask_contours(mask),
                                                        result.contours, style);
      files.push_back({job.overlay.string(), encode_png_or_other(job.overlay, overlay)});
    }
    for (const ContourFile& file : job.contours)
      files.push_back({file.path.string(),
                       settings.world && file.format == curvesmooth::ContourFormat::GeoJson
                           ? with_crs(curvesmooth::contours_to_geojson(to_world(result.contours, *geo),
                                                                       world_precision(*geo, settings.precision)),
                                      *geo)
                           : curvesmooth::format_contours(result.contours, mask.cols, mask.rows, file.format,
                                                          settings.precision)});
    if (writes_coco(job)) outcome.coco = curvesmooth::result_to_coco(result, coco_options(job, settings));
    if (!job.coco.empty()) files.push_back({job.coco.string(), outcome.coco + "\n"});
    if (job.coco_image_id == 0) outcome.coco.clear();
    if (!job.labelme.empty())
      files.push_back({job.labelme.string(), curvesmooth::result_to_labelme(result, labelme_options(job, settings)) + "\n"});
    if (!job.stats.empty()) {
      nlohmann::ordered_json stats = nlohmann::ordered_json::parse(curvesmooth::stats_to_json(result));
      stats["input"] = job.input;
      stats["threshold"] = settings.threshold_text;
      stats["invert"] = settings.threshold.invert;
      stats["simplify_px"] = settings.simplify_px;
      stats["contour_vertices"] = vertex_count(result.contours);
      stats["non_finite_pixels"] = non_finite;
      stats["georeferenced"] = geo.has_value();
      if (geo && geo->epsg > 0) stats["epsg"] = geo->epsg;
      if (settings.polish_given) stats["polish_px_requested"] = settings.options.polish_px;
      if (settings.data_sigma_given) stats["data_sigma_px_requested"] = settings.options.data_sigma_px;
      stats["precision"] = settings.precision;
      stats["foreground_pixels_in"] = cv::countNonZero(mask);
      stats["foreground_pixels_out"] = cv::countNonZero(result.mask);
      stats["components_in"] = counts.components_in;
      stats["holes_in"] = counts.holes_in;
      stats["components_out"] = counts.components_out;
      stats["holes_out"] = counts.holes_out;
      stats["components_removed"] = counts.components_removed;
      stats["holes_filled"] = counts.holes_filled;
      // replace: a file name that is not UTF-8 must not make the statistics unwritable
      const auto replace = nlohmann::ordered_json::error_handler_t::replace;
      files.push_back({job.stats.string(), stats.dump(2, ' ', false, replace) + "\n"});
    }
    try {
      curvesmooth::write_files_atomically(files);
    } catch (const curvesmooth::IoError& e) {
      throw Failure{kFailed, e.what()};
    }
    std::ostringstream summary;
    summary << job.input << ": " << result.contours.size() << " contours, " << vertex_count(result.contours)
            << " points, ";
    if (counts.components_removed > 0)  // never silent: what went below the radius
      summary << counts.components_removed << " of " << counts.components_in << " components removed, ";
    if (counts.holes_filled > 0) summary << counts.holes_filled << " of " << counts.holes_in << " holes filled, ";
    summary << std::fixed;
    summary.precision(2);
    summary << result.report.seconds << " s";
    if (settings.verbose) summary << "; " << model_summary(result.report);
    outcome.message = summary.str();
  } catch (const Failure& failure) {
    outcome = {failure.status, failure.message, {}};
  } catch (const std::bad_alloc&) {
    outcome = {kFailed, job.input + ": out of memory", {}};
  } catch (const std::exception& e) {
    outcome = {kFailed, job.input + ": " + e.what(), {}};
  }
  return outcome;
}
}  // namespace curvesmooth::cli
