#include "command_line.hpp"

#include "folder_jobs.hpp"
#include "messages.hpp"
#include "output_paths.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <thread>

#ifndef CURVESMOOTH_VERSION
#define CURVESMOOTH_VERSION "unknown"
#endif

namespace curvesmooth::cli {

namespace {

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

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine command;
  CLI::App app{"curvesmooth " CURVESMOOTH_VERSION
               ": smooths the boundaries of a binary mask (or a thresholded image) with the adaptive\n"
               "variational level-set method of Wang, Song, Tan and Wang (2009). Blobs thinner than about\n"
               "--radius pixels vanish; larger shapes keep their place and lose their jagged edges.",
               "curvesmooth"};
  app.footer(
      "INPUT may be a folder: then -o, --overlay, --contours, --labelme and --stats name folders (created\n"
      "if missing), outputs are NAME.png, NAME.overlay.png, NAME.contours.EXT, NAME.json and\n"
      "NAME.stats.json; --coco is one file for all inputs (image ids in sorted order). Files run in\n"
      "parallel (--jobs) and one bad file does not stop the others.\n"
      "Exit status: 0 success; 2 bad usage or option value; 3 input missing, unreadable or not an\n"
      "image; 4 processing or writing failed (folder mode: the worst status of any file).\n"
      "\n"
      "Examples:\n"
      "  curvesmooth mask.png -o smooth.png --overlay overlay.png\n"
      "  curvesmooth mask.png --contours shapes.geojson --contours shapes.svg --radius 6\n"
      "  curvesmooth masks/ --coco dataset.json --labelme annotations/\n"
      "  curvesmooth mask.png --overlay check.png --overlay-on photo.jpg\n"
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
  std::string overlay_on, coco, labelme;
  app.add_option("--overlay-on", overlay_on,
                 "draw the overlay on this image (same size as the input; a folder of images with the inputs' names "
                 "in folder mode) instead of the input");
  app.add_option("--coco", coco,
                 "COCO instance-segmentation JSON: polygons, RLE for objects with holes; one file for all inputs "
                 "in folder mode");
  app.add_option("--labelme", labelme, "labelme JSON (a folder in folder mode: NAME.json)");
  bool world = false;
  app.add_flag("--world", world,
               "GeoJSON contours in the map coordinates of a GeoTIFF input, with its CRS (a TIFF -o keeps the "
               "georeference with or without this flag)");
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
  std::string radius_text;
  CLI::Option* radius_option = app.add_option(
      "--radius", radius_text,
      "smoothing scale in pixels: blobs thinner than about R px vanish; lambda = 2 / (R * pixel size); auto (the "
      "default) = read from the mask, 2 to 16 px from its boundary's wiggle and its specks' sizes (the stats and "
      "--verbose report the estimate)");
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
  std::string min_size_text = "auto";
  app.add_option("--min-size", min_size_text,
                 "adaptive mesh: smallest edge length near the curve, in pixels (0.1 to 64); vertices grow like 1/PX; "
                 "auto = 1 px, and R / 8 above a radius of 8 px")
      ->capture_default_str();
  std::string model = "polished";
  app.add_option("--model", model,
                 "polished (the paper's TV-L1 model, then a curve-flow polish that removes the pixel-scale wiggle "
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
  bool no_keep_thin = false;
  app.add_flag("--no-keep-thin", no_keep_thin,
               "polished model: let TV-L1 remove thin parts too (by default a part narrower than the radius but "
               "at least 4 widths long, such as a tentacle, a twig or a crack, is kept; specks still go)");
  app.add_option("--scheme", scheme, "fast (primal-dual) or paper (the paper's explicit scheme, slow)")
      ->check(CLI::IsMember({"paper", "fast"}))
      ->capture_default_str();
  app.add_option("--simplify", simplify, "reduce contour vertices, at most PX pixels off, keeping the geometry valid");
  app.add_option("--jobs", jobs, "parallel files (folder mode) or threads (one file); 0 = all cores")
      ->capture_default_str();
  int threads = 0;
  app.add_option("--threads", threads,
                 "threads per file (every stage: the pixel stages, the meshing, the solver, the writers); 0 = "
                 "automatic: --jobs (all cores) for one file, the cores left to each file in folder mode; the "
                 "results are the same bits for every N")
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress or summary on stderr (errors are still printed)");
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose,
               "the summary line also gives the radius used, the noise it was read from (--radius auto, the default), "
               "the thin parts kept, the polish and the mesh");
  bool progress = false;
  app.add_flag("--progress", progress,
               "a progress line per adaptive cycle from the start, even when stderr is not a terminal (without it: "
               "on a terminal, once a single file has taken 2 s)");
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
  std::string background_rule = "touching-groups";
  app.add_option("--background-rule", background_rule,
                 "label mode: the background's level set: touching-groups (labels that touch smoothed once more "
                 "as one region), own (the whole background smoothed as one more label; slower) or complement "
                 "(where every label's level set is outside; cheapest, may open background where labels touch)")
      ->check(CLI::IsMember({"touching-groups", "own", "complement"}))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      command.exit_status = app.exit(e);
      return command;
    }
    throw Failure{kBadUsage, e.what()};
  }

  Settings& settings = command.settings;
  settings.quiet = quiet;
  settings.verbose = verbose;
  settings.labels = labels;
  settings.background_label = background_label;
  settings.background_rule = background_rule == "own"          ? curvesmooth::BackgroundRule::OwnLevelSet
                             : background_rule == "complement" ? curvesmooth::BackgroundRule::Complement
                                                               : curvesmooth::BackgroundRule::TouchingGroups;
  settings.precision = precision;
  settings.polish_given = polish_option->count() > 0;
  settings.data_sigma_given = data_sigma_option->count() > 0;
  settings.threshold_given = app.count("--threshold") > 0;
  {
    require(lambda_option->count() == 0 || (std::isfinite(lambda) && lambda > 0.0),
            "--lambda " + number(lambda) + ": must be a finite number > 0");
    const bool radius_auto = radius_text == "auto";
    if (radius_option->count() > 0 && !radius_auto) {
      std::size_t used = 0;
      try {
        radius = std::stod(radius_text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      require(used == radius_text.size() && std::isfinite(radius) && radius > 0.0,
              "--radius " + radius_text + ": must be a finite number > 0 or auto");
    }
    require(app.count("--h") == 0 || (std::isfinite(h) && h > 0.0 && h <= 1.0),
            "--h " + number(h) + ": must be a number in (0, 1] (normalized units)");
    // Below 0.1 px the mesh grows like 1/PX without changing the mask (1e-300 ran for 97 s, issue 18).
    double min_size = 0.0;  // automatic
    if (min_size_text != "auto") {
      std::size_t used = 0;
      try {
        min_size = std::stod(min_size_text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      require(used == min_size_text.size() && std::isfinite(min_size) && min_size >= 0.1 && min_size <= 64.0,
              "--min-size " + min_size_text + ": must be a number in [0.1, 64] (pixels) or auto");
    }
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
    require(labels || app.count("--background-rule") == 0, "--background-rule needs --labels");
    require(!(progress && quiet), "--progress and --quiet contradict each other");
    require(!(verbose && quiet), "--verbose and --quiet contradict each other");
    settings.world = world;
    // Options that would be ignored are errors, never silent (issue 17).
    for (const char* option : {"--invert", "--threshold", "--blur"})
      require(!labels || app.count(option) == 0,
              std::string(option) + " does not apply in label mode (--labels smooths each label's own mask)");
    require(precision >= -1 && precision <= 17,
            "--precision " + std::to_string(precision) + ": must be -1 (exact) or 0 to 17 decimals");
    require(!output.empty() || !overlay.empty() || !contours.empty() || !stats.empty() || !coco.empty() ||
                !labelme.empty(),
            "nothing to write: give -o/--output, --overlay, --contours, --coco, --labelme or --stats");
    require(overlay_on.empty() || !overlay.empty(), "--overlay-on needs --overlay");

    curvesmooth::Options& options = settings.options;
    if (lambda_option->count() > 0) options.lambda = lambda;
    if (radius_option->count() > 0 && !radius_auto) options.radius_px = radius;
    options.radius_auto = radius_auto;
    options.corners = corners;
    options.min_size_px = min_size;
    options.max_pixels = max_pixels;
    options.model = model == "paper" ? curvesmooth::Model::Paper : curvesmooth::Model::Polished;
    options.polish_px = polish;
    options.data_sigma_px = data_sigma;
    options.keep_thin = !no_keep_thin;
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
    settings.threads_given = threads > 0;
    settings.folder_contour_format = curvesmooth::contour_format_for("." + contours_format);
    try {
      curvesmooth::validate(settings.options);
      curvesmooth::validate(settings.threshold);
    } catch (const curvesmooth::InvalidInput& e) {
      throw Failure{kBadUsage, e.what()};
    }

    std::error_code error;
    const bool folder_mode = fs::is_directory(input, error);
    command.folder_mode = folder_mode;
    command.cores = cores;
    std::vector<Job>& jobs_to_run = command.jobs;
    require(folder_mode || contours_format_option->count() == 0,
            "--contours-format applies in folder mode only (a single file's format follows its --contours name)");
    require(folder_mode || (glob.empty() && !recursive),
            std::string(glob.empty() ? "--recursive" : "--glob") + " applies in folder mode only (INPUT is a file)");
    require(!folder_mode || contours.size() <= 1,
            "--contours: once in folder mode (a folder; the format comes from --contours-format)");
    // Progress per cycle for one file in binary mode (folder mode has a line per file; label mode solves
    // labels in parallel).
    if (!folder_mode && !labels && !quiet) settings.progress = progress ? 2 : ::isatty(STDERR_FILENO) ? 1 : 0;
    require(!progress || (!folder_mode && !labels), "--progress applies to a single file in binary mode");
    if (world) {
      const bool geojson = folder_mode ? contours_format == "geojson" && !contours.empty()
                                       : !contours.empty() && std::all_of(contours.begin(), contours.end(), [](const std::string& c) {
                                           return lower(fs::path(c).extension().string()) == ".geojson";
                                         });
      require(geojson, "--world needs GeoJSON contours (--contours FILE.geojson; --contours-format geojson in folder mode)");
    }
    if (folder_mode) {
      const FolderOutputs outputs{output, overlay, contours.empty() ? std::string() : contours.front(), stats, labelme,
                                  overlay_on};
      require(overlay_on.empty() || fs::is_directory(overlay_on, error),
              "--overlay-on " + overlay_on + ": must be a folder of images in folder mode");
      if (!coco.empty()) {  // one file for the whole folder, checked before any work
        check_parent_folder("--coco", coco);
        check_writable("--coco", coco);
        command.coco = coco;
      }
      jobs_to_run = folder_jobs(input, outputs, !coco.empty(), settings, FolderScan{glob, recursive});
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
      if (!coco.empty()) job.coco = coco, named.emplace_back("--coco", job.coco);
      if (!labelme.empty()) job.labelme = labelme, named.emplace_back("--labelme", job.labelme);
      job.overlay_on = overlay_on;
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
  }
  return command;
}

}  // namespace curvesmooth::cli
