#include <curvesmooth/errors.hpp>
#include <curvesmooth/contours.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace curvesmooth {

namespace {

std::string reason(int error) { return std::strerror(error); }

// Creates a new temporary file next to `path` (O_EXCL: an existing file is never opened), writes
// `bytes`, flushes and closes it. Returns its name.
std::string write_temporary(const std::string& path, const std::string& bytes) {
  std::string name;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    name = attempt == 0 ? path + ".tmp" : path + "." + std::to_string(attempt) + ".tmp";
    fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throw IoError(path + ": cannot write: " + reason(errno));
  }
  if (fd < 0) throw IoError(path + ": cannot write: too many stale temporary files next to it");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(name.c_str());
      throw IoError(path + ": cannot write: " + reason(error));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.c_str());
    throw IoError(path + ": cannot write: " + reason(error));
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(name.c_str());
    throw IoError(path + ": cannot write: " + reason(error));
  }
  return name;
}

}  // namespace

void write_files_atomically(const std::vector<PendingFile>& files) {
  std::vector<std::string> temporary;
  try {
    for (const PendingFile& file : files) {
      struct stat info {};
      if (::stat(file.path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
        throw IoError(file.path + ": cannot write: is a directory");
      temporary.push_back(write_temporary(file.path, file.bytes));
    }
  } catch (...) {
    for (const std::string& name : temporary) ::unlink(name.c_str());
    throw;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (std::rename(temporary[k].c_str(), files[k].path.c_str()) != 0) {
      const int error = errno;
      for (std::size_t j = k; j < files.size(); ++j) ::unlink(temporary[j].c_str());
      throw IoError(files[k].path + ": cannot write: " + reason(error));
    }
  }
}

}  // namespace curvesmooth
