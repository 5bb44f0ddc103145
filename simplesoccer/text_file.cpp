#include "simplesoccer/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace simplesoccer {

TextFile read_text_file(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {std::nullopt, "cannot open"};
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return {std::nullopt, "not a regular file"};
  std::string text;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return {std::nullopt, "cannot read"};
    if (n == 0) return {std::move(text), {}};
    text.append(chunk, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) return {std::nullopt, "larger than " + std::to_string(max_bytes) + " bytes"};
  }
}

}  // namespace simplesoccer
