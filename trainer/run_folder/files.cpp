#include "run_folder/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace run_folder {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const auto fail = [&](const char* what) {
    throw std::runtime_error(path.string() + ": cannot " + what + ": " + std::strerror(errno));
  };
  std::error_code ec;  // a missing folder is made, so that nothing measured is lost for want of it
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  // A link in the output's place could point anywhere: we replace files, never what links name.
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)))
    throw std::runtime_error(path.string() +
                             ": is a symbolic link; refused (an output is a file of its own)");
  // The temporary's name is unpredictable and created exclusively, so
  // no planted file or link under a known name is ever opened (mkostemp: O_CREAT | O_EXCL).
  std::string tmp = path.string() + ".tmp.XXXXXX";
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd < 0) fail("create");
  const auto give_up = [&](const char* what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    errno = saved;
    fail(what);
  };
  if (::fchmod(fd, 0644) != 0) give_up("create");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("write");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("flush");
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    fail("flush");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    fail("replace");
  }
  // The rename is durable only once the folder that holds it is synced.
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void check_writable(const std::filesystem::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const auto status = std::filesystem::symlink_status(path, ec);
  if (std::filesystem::is_symlink(status) || std::filesystem::is_directory(status))
    throw std::runtime_error(path.string() + ": cannot be written: it is a " +
                             (std::filesystem::is_symlink(status) ? "symbolic link" : "folder"));
  std::string probe = path.string() + ".tmp.XXXXXX";
  const int fd = ::mkostemp(probe.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot be written: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void refuse_links(const std::filesystem::path& dir) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() > 2) it.disable_recursion_pending();  // a run folder is two levels deep
    if (it->is_symlink(ec))
      throw std::runtime_error(it->path().string() +
                               ": a symbolic link in a run folder; refused (its files are files of its own)");
  }
}

void remove_unfinished_writes(const std::filesystem::path& dir) {
  std::error_code ec;
  std::vector<std::filesystem::path> unfinished;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() > 2) it.disable_recursion_pending();
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp.");
    if (at != std::string::npos && at + 11 == name.size() && it->is_regular_file(ec))
      unfinished.push_back(it->path());
  }
  for (const auto& p : unfinished) std::filesystem::remove(p, ec);
}

std::filesystem::path timestamped_folder(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::filesystem::path("runs") / (name + "-" + stamp);
}

}  // namespace run_folder
