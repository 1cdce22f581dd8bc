#include "folder_jobs.hpp"

#include "messages.hpp"
#include "output_paths.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <iterator>
#include <map>

namespace curvesmooth::cli {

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

// Folder mode: the images in `input` (hidden entries skipped), sorted by relative path. Each skipped
// entry is one note line (not with --quiet): why it was not taken.
std::vector<Job> folder_jobs(const std::string& input, const FolderOutputs& outputs, bool coco,
                             const Settings& settings, const FolderScan& scan) {
  const std::string &output = outputs.output, &overlay = outputs.overlay, &contours = outputs.contours,
                    &stats = outputs.stats, &labelme = outputs.labelme;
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
      {"-o", output}, {"--overlay", overlay}, {"--contours", contours}, {"--stats", stats}, {"--labelme", labelme}};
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
    if (!labelme.empty()) job.labelme = place("--labelme", labelme, ".json");  // labelme's own naming
    if (!outputs.overlay_on.empty()) job.overlay_on = fs::path(outputs.overlay_on) / name;
    if (coco) job.coco_image_id = static_cast<int>(jobs.size()) + 1;
    jobs.push_back(std::move(job));
  }
  return jobs;
}
}  // namespace curvesmooth::cli
