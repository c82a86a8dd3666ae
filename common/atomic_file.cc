#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace roadtest::common {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what, int err) {
  throw Error("output.301", path + ": " + what + " (" + std::strerror(err) + ")");
}

// Writes all of `content` to `fd`; false with errno set on a failure.
bool WriteAll(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

void WriteFileAtomically(const std::string& path, std::string_view content, mode_t mode) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (fd < 0) Fail(path, "cannot write the file", errno);
  // fchmod: the mode whatever the umask.
  bool ok = ::fchmod(fd, mode) == 0 && WriteAll(fd, content) && ::fsync(fd) == 0;
  const int err = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int why = ok ? errno : err;
    ::unlink(tmp.c_str());
    Fail(path, "cannot write the file", why);
  }
}

void MakePrivateDirs(const std::string& dir, mode_t mode) {
  namespace fs = std::filesystem;
  fs::path partial;
  for (const fs::path& part : fs::path(dir)) {
    partial /= part;
    if (part.empty() || part == "/") continue;
    if (::mkdir(partial.c_str(), mode) == 0) {
      if (::chmod(partial.c_str(), mode) != 0) Fail(partial.string(), "cannot set the mode", errno);
    } else if (errno != EEXIST) {
      Fail(partial.string(), "cannot create the folder", errno);
    } else if (!fs::is_directory(partial)) {
      Fail(partial.string(), "exists and is not a folder", ENOTDIR);
    }
  }
}

}  // namespace roadtest::common
