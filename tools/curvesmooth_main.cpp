// curvesmooth: the command line. One file or a folder of files in; smoothed masks, overlays,
// contours and statistics out. Every error is one line on stderr naming the file; outputs are
// written to temporary files and renamed, so no half-written file is ever left behind.
#include <curvesmooth/curvesmooth.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef CURVESMOOTH_VERSION
#define CURVESMOOTH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace {

// Exit statuses (documented in --help and the README; scripts rely on them).
constexpr int kOk = 0;
constexpr int kBadUsage = 2;
constexpr int kBadInput = 3;
constexpr int kFailed = 4;

/// A failure with its exit status; the message already names the file.
struct Failure {
  int status;
  std::string message;
};

std::mutex output_mutex;  // one line at a time on stderr

void print_error(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: error: " << message << "\n";
}

void print_warning(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: warning: " << message << "\n";
}

void print_note(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: " << message << "\n";
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Everything the command line sets, already checked.
struct Settings {
  curvesmooth::Options options;
  curvesmooth::ThresholdOptions threshold;
  std::string threshold_text = "otsu";
  double simplify_px = 0.0;
  int overlay_scale = 1;
  curvesmooth::ContourFormat folder_contour_format = curvesmooth::ContourFormat::Json;
  int jobs = 0;
  bool quiet = false;
  bool labels = false;       // --labels: a label image, each label smoothed on its own (issue 7)
  int background_label = 0;  // --background-label
  int precision = 3;         // --precision: decimals of contour coordinates (-1: exact)
  bool polish_given = false, data_sigma_given = false, threshold_given = false;  // for the warnings
};

// The outputs of one input; empty paths are not written.
struct ContourFile {
  fs::path path;
  curvesmooth::ContourFormat format = curvesmooth::ContourFormat::Json;
};

struct Job {
  std::string input;  // as the user would write it (folder / name)
  fs::path output, overlay, stats;
  std::vector<ContourFile> contours;  // --contours may be given several times: one solve, several files
};

struct Outcome {
  int status = kOk;
  std::string message;  // error message, or the success summary
};

// --- input ---

// Refuses an image over the pixel budget, naming its size and the flag (issue 18: a 874 KB PNG of
// 30000^2 pixels took 103 s and 11.2 GB).
void check_pixel_budget(const std::string& name, long long width, long long height, long long max_pixels) {
  if (width > 0 && height > 0 && width > max_pixels / height)
    throw Failure{kBadInput, name + ": " + std::to_string(width) + " x " + std::to_string(height) +
                                 " pixels is over the pixel budget of " + std::to_string(max_pixels) +
                                 " (raise it with --max-pixels)"};
}

cv::Mat read_image(const std::string& name, long long max_pixels) {
  std::error_code error;
  const fs::file_status status = fs::status(name, error);
  // fs::status reports a symlink loop or a forbidden folder as an error, not as "not found".
  if (error && error != std::errc::no_such_file_or_directory)
    throw Failure{kBadInput, name + ": cannot read: " + error.message()};
  if (!fs::exists(status)) throw Failure{kBadInput, name + ": no such file"};
  if (fs::is_directory(status)) throw Failure{kBadInput, name + ": is a folder, not an image"};
  std::ifstream in(name, std::ios::binary);
  if (!in) throw Failure{kBadInput, name + ": cannot read: " + std::strerror(errno)};
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Failure{kBadInput, name + ": cannot read: " + std::strerror(errno)};
  if (bytes.empty()) throw Failure{kBadInput, name + ": not an image (empty file)"};
  // From the header, before decoding; formats we cannot read the size of are checked after it.
  if (const auto size = curvesmooth::image_size_from_header(bytes.data(), bytes.size()))
    check_pixel_budget(name, size->width, size->height, max_pixels);
  cv::Mat image;
  {
    // Codecs (libpng, libtiff) print their own complaints on stderr; hide them, so that each error
    // stays one line of ours. Holding the output lock keeps other threads' lines from being hidden.
    const std::lock_guard<std::mutex> lock(output_mutex);
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    try {
      image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      image.release();
    }
    std::fflush(stderr);
    if (saved >= 0 && null >= 0) ::dup2(saved, STDERR_FILENO);
    if (saved >= 0) ::close(saved);
    if (null >= 0) ::close(null);
  }
  if (image.empty()) throw Failure{kBadInput, name + ": not an image"};
  check_pixel_budget(name, image.cols, image.rows, max_pixels);
  return image;
}

// --- one file through the pipeline ---

std::string encode_png_or_other(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  const std::string extension = lower(path.extension().string());
  if (!cv::imencode(extension, image, bytes)) throw Failure{kFailed, path.string() + ": cannot encode the image"};
  return std::string(bytes.begin(), bytes.end());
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

// `value` rounded to `digits` decimals (-1: as it is), as the contour writers round.
double round_to(double value, int digits) {
  if (digits < 0) return value;
  const double scale = std::pow(10.0, digits);
  return std::round(value * scale) / scale;
}

// The number of distinct values of a single-channel integer image that looks like a label image
// (more than two values, and flat: at least 90 % of horizontal neighbours equal, which a grey photo
// is not), else 0. Thresholding such an image between ids makes labels vanish (issue 17).
int label_like_values(const cv::Mat& image) {
  if (image.channels() != 1 || image.cols < 2 || (image.depth() != CV_8U && image.depth() != CV_16U && image.depth() != CV_32S))
    return 0;
  cv::Mat ids;
  image.convertTo(ids, CV_32S);
  std::size_t equal = 0;
  for (int r = 0; r < ids.rows; ++r) {
    const int* row = ids.ptr<int>(r);
    for (int c = 1; c < ids.cols; ++c) equal += row[c] == row[c - 1];
  }
  if (equal < 0.9 * ids.rows * (ids.cols - 1)) return 0;
  std::vector<int> values(ids.begin<int>(), ids.end<int>());
  std::sort(values.begin(), values.end());
  const int distinct = static_cast<int>(std::unique(values.begin(), values.end()) - values.begin());
  return distinct > 2 ? distinct : 0;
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
    if (!cv::imencode(lower(path.extension().string()), probe, bytes)) return false;
    const cv::Mat back = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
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

// Label mode (--labels, issue 7): each label smoothed on its own and reassembled as a partition.
Outcome run_label_job(const Job& job, const Settings& settings, const cv::Mat& image) {
  const int depth = image.depth();
  if (image.channels() != 1 || (depth != CV_8U && depth != CV_16U && depth != CV_32S))
    throw Failure{kBadInput, job.input + ": --labels needs a single-channel 8-, 16- or 32-bit integer label image"};
  const int output_depth = job.output.empty() ? depth : label_output_depth(job, image);
  curvesmooth::LabelOptions options;
  options.smoothing = settings.options;
  options.background_label = settings.background_label;
  curvesmooth::LabelResult result;
  try {
    result = curvesmooth::smooth_labels(image, options);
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
    files.push_back({job.output.string(), encode_png_or_other(job.output, labels_out)});
  }
  if (!job.overlay.empty()) {
    curvesmooth::OverlayStyle style;
    style.scale = settings.overlay_scale;
    style.thickness_px = std::max(1, settings.overlay_scale / 2);
    style.image_gain = 0.45;
    style.input_colour = cv::Scalar(110, 110, 110);  // grey: the colours belong to the labels
    files.push_back({job.overlay.string(),
                     encode_png_or_other(job.overlay, curvesmooth::draw_label_overlay(image, image, result, style))});
  }
  if (!job.contours.empty()) {
    // The label writers take no precision: round the coordinates here, after the overlay used them.
    curvesmooth::LabelResult rounded = result;
    for (curvesmooth::LabelContour& c : rounded.contours)
      for (curvesmooth::Point2& p : c.contour.points) p = {round_to(p.x, settings.precision), round_to(p.y, settings.precision)};
    std::vector<curvesmooth::Contour> plain;  // SVG has no label field: the rings as they are
    for (const curvesmooth::LabelContour& c : rounded.contours) plain.push_back(c.contour);
    for (const ContourFile& file : job.contours)
      files.push_back({file.path.string(), file.format == curvesmooth::ContourFormat::Json
                                               ? curvesmooth::label_contours_to_json(rounded)
                                           : file.format == curvesmooth::ContourFormat::GeoJson
                                               ? curvesmooth::label_contours_to_geojson(rounded)
                                               : curvesmooth::contours_to_svg(plain, image.cols, image.rows)});
  }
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
  return {kOk, summary.str()};
}

Outcome run_job(const Job& job, const Settings& settings) {
  Outcome outcome;
  try {
    const cv::Mat image = read_image(job.input, settings.options.max_pixels);
    if (settings.labels) return run_label_job(job, settings, image);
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
      result = curvesmooth::smooth(mask, settings.options);
    } catch (const std::bad_alloc&) {
      throw Failure{kFailed, job.input + ": smoothing failed: out of memory"};
    } catch (const std::exception& e) {
      throw Failure{kFailed, job.input + ": smoothing failed: " + e.what()};
    }
    if (settings.simplify_px > 0.0) result.contours = curvesmooth::simplify(result.contours, settings.simplify_px);

    warn_if_clamped(job, settings, result.report);
    std::vector<curvesmooth::PendingFile> files;
    if (!job.output.empty()) files.push_back({job.output.string(), encode_png_or_other(job.output, result.mask)});
    if (!job.overlay.empty()) {
      curvesmooth::OverlayStyle style;
      style.scale = settings.overlay_scale;
      style.thickness_px = std::max(1, settings.overlay_scale / 2);
      if (is_two_valued(image)) style.image_gain = 0.45;  // lines stand out better on a grey mask
      const cv::Mat overlay =
          curvesmooth::draw_overlay(image, curvesmooth::mask_contours(mask), result.contours, style);
      files.push_back({job.overlay.string(), encode_png_or_other(job.overlay, overlay)});
    }
    for (const ContourFile& file : job.contours)
      files.push_back({file.path.string(), curvesmooth::format_contours(result.contours, mask.cols, mask.rows,
                                                                        file.format, settings.precision)});
    if (!job.stats.empty()) {
      nlohmann::ordered_json stats = nlohmann::ordered_json::parse(curvesmooth::stats_to_json(result));
      stats["input"] = job.input;
      stats["threshold"] = settings.threshold_text;
      stats["invert"] = settings.threshold.invert;
      stats["simplify_px"] = settings.simplify_px;
      stats["contour_vertices"] = vertex_count(result.contours);
      stats["non_finite_pixels"] = non_finite;
      if (settings.polish_given) stats["polish_px_requested"] = settings.options.polish_px;
      if (settings.data_sigma_given) stats["data_sigma_px_requested"] = settings.options.data_sigma_px;
      stats["precision"] = settings.precision;
      stats["foreground_pixels_in"] = cv::countNonZero(mask);
      stats["foreground_pixels_out"] = cv::countNonZero(result.mask);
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
            << " points, " << std::fixed;
    summary.precision(2);
    summary << result.report.seconds << " s";
    outcome.message = summary.str();
  } catch (const Failure& failure) {
    outcome = {failure.status, failure.message};
  } catch (const std::bad_alloc&) {
    outcome = {kFailed, job.input + ": out of memory"};
  } catch (const std::exception& e) {
    outcome = {kFailed, job.input + ": " + e.what()};
  }
  return outcome;
}

// --- checks of the command line ---

void require(bool ok, const std::string& message) {
  if (!ok) throw Failure{kBadUsage, message};
}

// Lossy codecs would turn a 0/255 mask into many grey levels (JPEG's 16 around every edge).
bool is_lossy_name(const fs::path& path) {
  static const char* const kLossy[] = {".jpg", ".jpeg", ".jpe", ".jp2", ".webp", ".hdr", ".pic", ".avif"};
  const std::string extension = lower(path.extension().string());
  return std::any_of(std::begin(kLossy), std::end(kLossy), [&](const char* e) { return extension == e; });
}

void check_image_output(const std::string& option, const fs::path& path) {
  require(!path.filename().empty(), option + " " + path.string() + ": needs a file name");
  require(cv::haveImageWriter(path.string()),
          option + " " + path.string() + ": unknown image type (use .png, .tif, .bmp, ...)");
}

void check_lossless(const std::string& option, const fs::path& path) {
  require(!is_lossy_name(path), option + " " + path.string() + ": " + lower(path.extension().string()) +
                                    " is lossy and would blur the mask (use .png or .tif)");
}

void check_parent_folder(const std::string& option, const fs::path& path) {
  std::error_code error;
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  require(fs::is_directory(parent, error),
          option + " " + path.string() + ": folder " + parent.string() + " does not exist");
}

// What would make the final write fail, found before any work: the name taken by a folder, a
// symlink loop, or a folder we may not write in. Exit 4, as the write itself would give.
void check_writable(const std::string& option, const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory)
    throw Failure{kFailed, option + " " + path.string() + ": cannot write: " + error.message()};
  if (fs::is_directory(status))
    throw Failure{kFailed, option + " " + path.string() + ": cannot write: is a folder"};
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (::access(parent.c_str(), W_OK) != 0)
    throw Failure{kFailed, option + " " + path.string() + ": cannot write in " + parent.string() + ": " +
                               std::strerror(errno)};
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

bool is_image_name(const fs::path& path) {
  static const char* const kExtensions[] = {".png", ".jpg", ".jpeg", ".jpe", ".tif", ".tiff", ".bmp",
                                            ".dib", ".pbm", ".pgm",  ".ppm", ".pnm", ".pxm",  ".webp",
                                            ".jp2", ".exr", ".hdr",  ".pic", ".sr",  ".ras"};
  const std::string extension = lower(path.extension().string());
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return extension == e; });
}

std::string contour_extension(curvesmooth::ContourFormat format) {
  switch (format) {
    case curvesmooth::ContourFormat::Json:
      return ".json";
    case curvesmooth::ContourFormat::Svg:
      return ".svg";
    case curvesmooth::ContourFormat::GeoJson:
      return ".geojson";
  }
  return ".json";
}

void make_folder(const std::string& option, const fs::path& folder) {
  std::error_code error;
  if (fs::is_directory(folder, error)) return;
  fs::create_directories(folder, error);
  require(!error, option + " " + folder.string() + ": cannot create the folder: " + error.message());
}

// What folder mode takes: --glob, --recursive; the entries it passes over are listed (issue 17).
struct FolderScan {
  std::string glob;        // fnmatch pattern on the file name; empty: any image name
  bool recursive = false;  // walk subfolders too; outputs mirror them
};

// Folder mode: the images in `input` (hidden entries skipped), sorted by relative path. Each skipped
// entry is one note line (not with --quiet): why it was not taken.
std::vector<Job> folder_jobs(const std::string& input, const std::string& output, const std::string& overlay,
                             const std::string& contours, const std::string& stats, const Settings& settings,
                             const FolderScan& scan) {
  std::vector<fs::path> names;  // relative to input
  std::vector<std::string> skipped;
  std::error_code error;
  const fs::path in_folder(input);
  const auto visit = [&](const fs::directory_entry& entry) {
    const fs::path relative = entry.path().lexically_relative(in_folder);
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') return;
    std::error_code kind;
    if (entry.is_directory(kind)) {
      if (!scan.recursive) skipped.push_back(relative.string() + "/ (a folder; --recursive takes it)");
      return;
    }
    if (!scan.glob.empty()) {
      if (::fnmatch(scan.glob.c_str(), name.c_str(), 0) != 0) {
        skipped.push_back(relative.string() + " (does not match --glob " + scan.glob + ")");
        return;
      }
    } else if (!is_image_name(entry.path())) {
      skipped.push_back(relative.string() + " (not an image name)");
      return;
    }
    names.push_back(relative);
  };
  if (scan.recursive) {
    fs::recursive_directory_iterator it(input, fs::directory_options::skip_permission_denied, error), end;
    for (; !error && it != end; it.increment(error)) {
      const std::string name = it->path().filename().string();
      if (!name.empty() && name[0] == '.' && it->is_directory()) it.disable_recursion_pending();  // hidden
      visit(*it);
    }
  } else {
    for (fs::directory_iterator it(input, error), end; !error && it != end; it.increment(error)) visit(*it);
  }
  if (error) throw Failure{kBadInput, input + ": cannot read the folder: " + error.message()};
  std::sort(skipped.begin(), skipped.end());
  if (!settings.quiet)
    for (const std::string& entry : skipped) print_note("skipped " + (in_folder / entry).string());
  if (names.empty()) throw Failure{kBadInput, input + ": no images in the folder"};
  std::sort(names.begin(), names.end());

  const std::pair<std::string, std::string> folders[] = {
      {"-o", output}, {"--overlay", overlay}, {"--contours", contours}, {"--stats", stats}};
  for (const auto& [option, folder] : folders) {
    if (folder.empty()) continue;
    require(!same_file(in_folder, folder), option + " " + folder + ": must not be the input folder");
    make_folder(option, folder);
  }
  // Outputs are named by the input's stem; when two inputs share a stem (a.png, a.tif) both keep
  // their whole name instead, so no output is written twice. Subfolders are made as needed.
  std::map<std::string, int> stems;
  for (const fs::path& name : names) ++stems[(name.parent_path() / name.stem()).string()];
  std::vector<Job> jobs;
  for (const fs::path& name : names) {
    const fs::path stem = name.parent_path() / name.stem();
    const std::string base = stems[stem.string()] > 1 ? name.string() : stem.string();
    const auto place = [&](const std::string& option, const std::string& folder, const std::string& suffix) {
      const fs::path path = fs::path(folder) / (base + suffix);
      if (!name.parent_path().empty()) make_folder(option, path.parent_path());
      return path;
    };
    Job job;
    job.input = (in_folder / name).string();
    if (!output.empty()) job.output = place("-o", output, ".png");
    if (!overlay.empty()) job.overlay = place("--overlay", overlay, ".overlay.png");
    if (!contours.empty())
      job.contours.push_back({place("--contours", contours, ".contours" + contour_extension(settings.folder_contour_format)),
                              settings.folder_contour_format});
    if (!stats.empty()) job.stats = place("--stats", stats, ".stats.json");
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// Parses --threshold otsu|adaptive|VALUE.
void parse_threshold(const std::string& text, curvesmooth::ThresholdOptions& threshold) {
  const std::string word = lower(text);
  if (word == "otsu") {
    threshold.method = curvesmooth::ThresholdMethod::Otsu;
    return;
  }
  if (word == "adaptive") {
    threshold.method = curvesmooth::ThresholdMethod::Adaptive;
    return;
  }
  std::size_t used = 0;
  double value = std::nan("");
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  require(used == text.size() && std::isfinite(value),
          "--threshold " + text + ": must be otsu, adaptive or a finite number");
  threshold.method = curvesmooth::ThresholdMethod::Fixed;
  threshold.value = value;
}

int run(int argc, char** argv) {
  CLI::App app{"curvesmooth " CURVESMOOTH_VERSION
               ": smooths the boundaries of a binary mask (or a thresholded image) with the adaptive\n"
               "variational level-set method of Wang, Song, Tan and Wang (2009). Blobs thinner than about\n"
               "--radius pixels vanish; larger shapes keep their place and lose their jagged edges.",
               "curvesmooth"};
  app.footer(
      "INPUT may be a folder: then -o, --overlay, --contours and --stats name folders (created if\n"
      "missing), outputs are NAME.png, NAME.overlay.png, NAME.contours.EXT and NAME.stats.json, files\n"
      "run in parallel (--jobs) and one bad file does not stop the others.\n"
      "Exit status: 0 success; 2 bad usage or option value; 3 input missing, unreadable or not an\n"
      "image; 4 processing or writing failed (folder mode: the worst status of any file).\n"
      "\n"
      "Examples:\n"
      "  curvesmooth mask.png -o smooth.png --overlay overlay.png\n"
      "  curvesmooth mask.png --contours shapes.geojson --contours shapes.svg --radius 6\n"
      "  curvesmooth photo.jpg -o mask.png --threshold otsu --blur 1.5 --stats stats.json\n"
      "  curvesmooth cells_labels.tif --labels -o smoothed_labels.tif --contours cells.json\n"
      "  curvesmooth masks/ -o out/ --glob '*_mask.png' --recursive --jobs 2");
  app.set_version_flag("--version", std::string("curvesmooth ") + CURVESMOOTH_VERSION);

  std::string input, output, overlay, stats, contours_format = "json";
  std::vector<std::string> contours;
  std::string threshold = "otsu", mesh = "adaptive", scheme = "fast";
  double lambda = 0.0, radius = 0.0, h = 0.0, simplify = 0.0, blur = 0.0;
  int jobs = 0, overlay_scale = 1;
  bool invert = false, quiet = false;
  bool corners = false;
  app.add_option("INPUT", input, "input image or mask (any format OpenCV reads), or a folder of them")->required();
  app.add_option("-o,--output", output,
                 "smoothed mask, 8-bit 0/255, same size as the input, lossless (.png, .tif, ...); a folder in folder mode");
  app.add_option("--overlay", overlay, "image with the input boundary (orange) and the smoothed one (cyan)");
  app.add_option("--overlay-scale", overlay_scale, "draw the overlay N times larger (close-ups)")
      ->capture_default_str();
  app.add_option("--contours", contours,
                 "smoothed contours in pixel coordinates: FILE.svg, FILE.json or FILE.geojson; may be given several "
                 "times (one solve, several files)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  CLI::Option* contours_format_option =
      app.add_option("--contours-format", contours_format, "folder mode: format of the contour files")
          ->check(CLI::IsMember({"json", "svg", "geojson"}));
  int precision = 3;
  app.add_option("--precision", precision, "decimals of contour coordinates (pixels); -1 = exact (17 digits)")
      ->capture_default_str();
  std::string glob;
  bool recursive = false;
  app.add_option("--glob", glob, "folder mode: take the files whose name matches PATTERN (e.g. '*_mask.png')");
  app.add_flag("--recursive", recursive, "folder mode: walk subfolders too; outputs mirror them");
  app.add_option("--stats", stats, "statistics of the run as JSON (energy, seconds, lambda, vertices, cycles)");
  CLI::Option* lambda_option =
      app.add_option("--lambda", lambda, "fidelity weight in normalized units (longer image side = 1)");
  CLI::Option* radius_option = app.add_option(
      "--radius", radius,
      "smoothing scale in pixels: blobs thinner than about R px vanish; lambda = 2 / (R * pixel size) (default " +
          number(curvesmooth::Options{}.radius_px) + ")");
  lambda_option->excludes(radius_option);
  app.add_option("--threshold", threshold,
                 "otsu, adaptive or a fixed VALUE (foreground where intensity > VALUE; use 0 for label images); "
                 "two-valued images are used as masks as they are")
      ->capture_default_str();
  app.add_flag("--corners", corners,
               "keep corners: after a first solve, raise lambda towards each detected corner");
  app.add_flag("--invert", invert, "swap foreground and background after thresholding");
  app.add_option("--blur", blur, "Gaussian pre-blur (sigma, pixels) of grey-level images before thresholding");
  app.add_option("--mesh", mesh, "adaptive or uniform")
      ->check(CLI::IsMember({"adaptive", "uniform"}))
      ->capture_default_str();
  app.add_option("--h", h, "mesh size, normalized units: the uniform mesh's size, or the adaptive loop's first size");
  double min_size = curvesmooth::Options{}.min_size_px;
  app.add_option("--min-size", min_size,
                 "adaptive mesh: smallest edge length near the curve, in pixels; vertices grow like 1/PX")
      ->capture_default_str();
  std::string model = "polished";
  app.add_option("--model", model,
                 "polished (the paper's TV-L1 model, then a heat-flow polish that removes the pixel-scale wiggle "
                 "it leaves, held off at corners) or paper (the paper's model alone)")
      ->check(CLI::IsMember({"polished", "paper"}))
      ->capture_default_str();
  double polish = curvesmooth::Options{}.polish_px;
  CLI::Option* polish_option = app.add_option(
      "--polish", polish, "polished model: Gaussian scale SIGMA (px) of the polish on images up to 512 px (larger images: the same "
      "fraction of the image), at most 1.5 x the radius; 0 = none");
  polish_option->capture_default_str();
  double data_sigma = curvesmooth::Options{}.data_sigma_px;
  CLI::Option* data_sigma_option = app.add_option(
      "--data-sigma", data_sigma, "polished model: the fit is to the input mask seen at this Gaussian scale (px), "
      "so pixel-sized gaps, spurs and steps stop counting as boundary; at most a quarter of the radius; 0 = the raw mask");
  data_sigma_option->capture_default_str();
  app.add_option("--scheme", scheme, "fast (primal-dual) or paper (the paper's explicit scheme, slow)")
      ->check(CLI::IsMember({"paper", "fast"}))
      ->capture_default_str();
  app.add_option("--simplify", simplify, "reduce contour vertices, at most PX pixels off, keeping the geometry valid");
  app.add_option("--jobs", jobs, "parallel files (folder mode) or threads (one file); 0 = all cores")
      ->capture_default_str();
  int threads = curvesmooth::Options{}.threads;
  app.add_option("--threads", threads,
                 "threads of the level-set solver per file; 0 = all cores; the results are the same bits for every N")
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress or summary on stderr (errors are still printed)");
  long long max_pixels = curvesmooth::Options{}.max_pixels;
  app.add_option("--max-pixels", max_pixels,
                 "pixel budget: an input with more than N pixels (width x height, read from the file's header "
                 "before decoding) is refused with exit 3")
      ->capture_default_str();
  bool labels = false;
  int background_label = 0;
  app.add_flag("--labels", labels,
               "label image mode (8/16-bit or 32-bit ids): each label smoothed on its own, -o is a label image "
               "of the input's type; without it a many-valued image is thresholded");
  app.add_option("--background-label", background_label, "label mode: the background's value")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    print_error(e.what());
    return kBadUsage;
  }

  Settings settings;
  settings.quiet = quiet;
  settings.labels = labels;
  settings.background_label = background_label;
  settings.precision = precision;
  settings.polish_given = polish_option->count() > 0;
  settings.data_sigma_given = data_sigma_option->count() > 0;
  settings.threshold_given = app.count("--threshold") > 0;
  try {
    require(lambda_option->count() == 0 || (std::isfinite(lambda) && lambda > 0.0),
            "--lambda " + number(lambda) + ": must be a finite number > 0");
    require(radius_option->count() == 0 || (std::isfinite(radius) && radius > 0.0),
            "--radius " + number(radius) + ": must be a finite number > 0");
    require(app.count("--h") == 0 || (std::isfinite(h) && h > 0.0 && h <= 1.0),
            "--h " + number(h) + ": must be a number in (0, 1] (normalized units)");
    // Below 0.1 px the mesh grows like 1/PX without changing the mask (1e-300 ran for 97 s, issue 18).
    require(std::isfinite(min_size) && min_size >= 0.1 && min_size <= 64.0,
            "--min-size " + number(min_size) + ": must be a number in [0.1, 64] (pixels)");
    require(std::isfinite(polish) && polish >= 0.0 && polish <= 64.0,
            "--polish " + number(polish) + ": must be a number in [0, 64] (pixels)");
    require(model != "paper" || polish_option->count() == 0, "--polish needs --model polished");
    require(std::isfinite(data_sigma) && data_sigma >= 0.0 && data_sigma <= 16.0,
            "--data-sigma " + number(data_sigma) + ": must be a number in [0, 16] (pixels)");
    require(model != "paper" || data_sigma_option->count() == 0, "--data-sigma needs --model polished");
    require(!corners || data_sigma_option->count() == 0,
            "--data-sigma is not used with --corners (a blur would round the corners it keeps)");
    require(std::isfinite(simplify) && simplify >= 0.0,
            "--simplify " + number(simplify) + ": must be a finite number >= 0");
    require(std::isfinite(blur) && blur >= 0.0, "--blur " + number(blur) + ": must be a finite number >= 0");
    require(overlay_scale >= 1 && overlay_scale <= 16,
            "--overlay-scale " + std::to_string(overlay_scale) + ": must be in [1, 16]");
    require(jobs >= 0, "--jobs " + std::to_string(jobs) + ": must be >= 0");
    require(max_pixels > 0, "--max-pixels " + std::to_string(max_pixels) + ": must be > 0");
    require(labels || app.count("--background-label") == 0, "--background-label needs --labels");
    // Options that would be ignored are errors, never silent (issue 17).
    for (const char* option : {"--simplify", "--invert", "--threshold", "--blur"})
      require(!labels || app.count(option) == 0,
              std::string(option) + " does not apply in label mode (--labels smooths each label's own mask)");
    require(precision >= -1 && precision <= 17,
            "--precision " + std::to_string(precision) + ": must be -1 (exact) or 0 to 17 decimals");
    require(!output.empty() || !overlay.empty() || !contours.empty() || !stats.empty(),
            "nothing to write: give -o/--output, --overlay, --contours or --stats");

    curvesmooth::Options& options = settings.options;
    if (lambda_option->count() > 0) options.lambda = lambda;
    if (radius_option->count() > 0) options.radius_px = radius;
    options.corners = corners;
    options.min_size_px = min_size;
    options.max_pixels = max_pixels;
    options.model = model == "paper" ? curvesmooth::Model::Paper : curvesmooth::Model::Polished;
    options.polish_px = polish;
    options.data_sigma_px = data_sigma;
    options.mesh = mesh == "uniform" ? curvesmooth::MeshMode::Uniform : curvesmooth::MeshMode::Adaptive;
    options.scheme = scheme == "paper" ? curvesmooth::Scheme::Paper : curvesmooth::Scheme::Fast;
    if (app.count("--h") > 0) {
      if (options.mesh == curvesmooth::MeshMode::Uniform)
        options.h = h;
      else
        options.h0 = h;
    }
    parse_threshold(threshold, settings.threshold);
    settings.threshold_text = threshold;
    settings.threshold.invert = invert;
    settings.threshold.blur_sigma_px = blur;
    settings.simplify_px = simplify;
    settings.overlay_scale = overlay_scale;
    // More threads than cores gains nothing, and libgomp crashed on --jobs 100000 (issue 18).
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (jobs > cores)
      print_warning("--jobs " + std::to_string(jobs) + ": this machine has " + std::to_string(cores) +
                    " cores; using " + std::to_string(cores));
    settings.jobs = jobs > 0 ? std::min(jobs, cores) : cores;
    require(threads >= 0, "--threads " + std::to_string(threads) + ": must be >= 0");
    if (threads > cores)
      print_warning("--threads " + std::to_string(threads) + ": this machine has " + std::to_string(cores) +
                    " cores; using " + std::to_string(cores));
    settings.options.threads = threads > 0 ? std::min(threads, cores) : cores;
    settings.folder_contour_format = curvesmooth::contour_format_for("." + contours_format);
    try {
      curvesmooth::validate(settings.options);
      curvesmooth::validate(settings.threshold);
    } catch (const curvesmooth::InvalidInput& e) {
      throw Failure{kBadUsage, e.what()};
    }

    std::error_code error;
    const bool folder_mode = fs::is_directory(input, error);
    std::vector<Job> jobs_to_run;
    require(folder_mode || contours_format_option->count() == 0,
            "--contours-format applies in folder mode only (a single file's format follows its --contours name)");
    require(folder_mode || (glob.empty() && !recursive),
            std::string(glob.empty() ? "--recursive" : "--glob") + " applies in folder mode only (INPUT is a file)");
    require(!folder_mode || contours.size() <= 1,
            "--contours: once in folder mode (a folder; the format comes from --contours-format)");
    if (folder_mode) {
      jobs_to_run = folder_jobs(input, output, overlay, contours.empty() ? std::string() : contours.front(), stats,
                                settings, FolderScan{glob, recursive});
    } else {
      Job job;
      job.input = input;
      job.output = output;
      job.overlay = overlay;
      job.stats = stats;
      // Every output named: checked for its type, its folder and writability before any work.
      std::vector<std::pair<std::string, fs::path>> named;
      if (!output.empty()) {
        check_image_output("-o", job.output);
        check_lossless("-o", job.output);
        named.emplace_back("-o", job.output);
      }
      if (!overlay.empty()) check_image_output("--overlay", job.overlay), named.emplace_back("--overlay", job.overlay);
      for (const std::string& name : contours) {
        ContourFile file{name};
        try {
          file.format = curvesmooth::contour_format_for(name);
        } catch (const curvesmooth::InvalidInput& e) {
          throw Failure{kBadUsage, std::string("--contours ") + e.what()};
        }
        job.contours.push_back(file);
        named.emplace_back("--contours", file.path);
      }
      if (!stats.empty()) named.emplace_back("--stats", job.stats);
      for (const auto& [option, path] : named) check_parent_folder(option, path);
      for (const auto& [option, path] : named) check_writable(option, path);
      // Every output is a different file, and none is the input.
      for (std::size_t a = 0; a < named.size(); ++a) {
        require(!same_file(named[a].second, input),
                named[a].first + " " + named[a].second.string() + ": would overwrite the input");
        for (std::size_t b = a + 1; b < named.size(); ++b)
          require(!same_file(named[a].second, named[b].second),
                  named[a].first + " and " + named[b].first + " name the same file " + named[b].second.string());
      }
      jobs_to_run.push_back(std::move(job));
    }

    if (!folder_mode) {
      omp_set_num_threads(settings.jobs);
      const Outcome outcome = run_job(jobs_to_run.front(), settings);
      if (outcome.status != kOk) {
        print_error(outcome.message);
        return outcome.status;
      }
      if (!settings.quiet) print_note(outcome.message);
      return kOk;
    }

    // Folder mode: a pool of workers takes files in order; each file's library call runs on one
    // thread when the pool is as large as the machine, so the two levels do not oversubscribe it.
    const auto start = std::chrono::steady_clock::now();
    const int workers = std::min<int>(settings.jobs, static_cast<int>(jobs_to_run.size()));
    const int threads_per_file = std::max(1, cores / workers);
    if (workers > 1) cv::setNumThreads(1);
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::vector<Outcome> outcomes(jobs_to_run.size());
    const auto work = [&] {
      omp_set_num_threads(threads_per_file);
      for (std::size_t k = next++; k < jobs_to_run.size(); k = next++) {
        outcomes[k] = run_job(jobs_to_run[k], settings);
        const std::size_t finished = ++done;
        const std::string counter = "[" + std::to_string(finished) + "/" + std::to_string(jobs_to_run.size()) + "] ";
        if (outcomes[k].status != kOk)
          print_error(outcomes[k].message);
        else if (!settings.quiet)
          print_note(counter + outcomes[k].message);
      }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& thread : pool) thread.join();

    int status = kOk;
    std::string failed;
    std::size_t failures = 0;
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
      if (outcomes[k].status == kOk) continue;
      status = std::max(status, outcomes[k].status);
      failed += (failures++ ? ", " : "") + jobs_to_run[k].input;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (failures > 0) {
      print_error(std::to_string(failures) + " of " + std::to_string(outcomes.size()) + " files failed: " + failed);
    } else if (!settings.quiet) {
      std::ostringstream summary;
      summary << outcomes.size() << " files done in " << std::fixed;
      summary.precision(1);
      summary << seconds << " s";
      print_note(summary.str());
    }
    return status;
  } catch (const Failure& failure) {
    print_error(failure.message);
    return failure.status;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    print_error("unknown failure");
  }
  return kFailed;
}
