#include "codec_plugin.hpp"

#include "image_codecs.hpp"
#include "opencv_codecs_plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <mutex>

#ifndef CURVESMOOTH_PLUGIN_RELATIVE_DIR
#define CURVESMOOTH_PLUGIN_RELATIVE_DIR "../lib"
#endif

namespace curvesmooth::cli {

const char* const kCodecPluginName = "libcurvesmooth_opencv_codecs.so";

namespace {

struct Plugin {
  decltype(&curvesmooth_imdecode) decode = nullptr;
  decltype(&curvesmooth_imencode) encode = nullptr;
  decltype(&curvesmooth_have_image_writer) have_writer = nullptr;
  std::string error;  // why it could not be loaded (dlerror), when decode is null
};

std::string executable_folder() {
  char path[PATH_MAX];
  const ssize_t length = ::readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (length <= 0) return ".";
  const std::string exe(path, static_cast<std::size_t>(length));
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

// Where it is looked for: $CURVESMOOTH_CODECS_PLUGIN (a packager's or a test's full path), next to the
// executable (the build tree), then the installed library folder relative to the installed executable.
Plugin load() {
  std::vector<std::string> candidates;
  if (const char* given = std::getenv("CURVESMOOTH_CODECS_PLUGIN"); given && *given) candidates.push_back(given);
  const std::string folder = executable_folder();
  candidates.push_back(folder + "/" + kCodecPluginName);
  candidates.push_back(folder + "/" CURVESMOOTH_PLUGIN_RELATIVE_DIR "/" + kCodecPluginName);
  Plugin plugin;
  for (const std::string& candidate : candidates) {
    void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      plugin.error += (plugin.error.empty() ? "" : "; ") + std::string(::dlerror());  // every place tried
      continue;
    }
    plugin.decode = reinterpret_cast<decltype(plugin.decode)>(::dlsym(handle, "curvesmooth_imdecode"));
    plugin.encode = reinterpret_cast<decltype(plugin.encode)>(::dlsym(handle, "curvesmooth_imencode"));
    plugin.have_writer =
        reinterpret_cast<decltype(plugin.have_writer)>(::dlsym(handle, "curvesmooth_have_image_writer"));
    if (plugin.decode && plugin.encode && plugin.have_writer) {
      plugin.error.clear();
      return plugin;  // the handle stays open for the life of the process
    }
    ::dlclose(handle);
    plugin = Plugin{};
    plugin.error = candidate + ": not a curvesmooth codec plugin (missing symbols)";
  }
  return plugin;
}

const Plugin& plugin_for(const std::string& format) {
  static std::once_flag once;
  static Plugin plugin;
  std::call_once(once, [] { plugin = load(); });
  if (!plugin.decode)
    throw CodecPluginMissing("format " + format + " needs " + kCodecPluginName + ": " + plugin.error);
  return plugin;
}

}  // namespace

cv::Mat plugin_decode(const std::vector<unsigned char>& bytes, const std::string& format) {
  const Plugin& plugin = plugin_for(format);
  cv::Mat image;
  if (bytes.empty() || !plugin.decode(bytes.data(), bytes.size(), &image)) return cv::Mat();
  return image;
}

bool plugin_encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& bytes) {
  return plugin_for(extension).encode(extension.c_str(), &image, &bytes) == 1;
}

bool plugin_have_image_writer(const std::string& path, const std::string& format) {
  return plugin_for(format).have_writer(path.c_str()) == 1;
}

}  // namespace curvesmooth::cli
