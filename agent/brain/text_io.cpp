#include "brain/text_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace brain {

std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes) {
  // Opened without blocking and checked on the descriptor, so that a FIFO or a device
  // (/dev/zero, /dev/stdin) is refused before a read could block or run for ever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open " + std::string(what));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw std::runtime_error(path.string() + ": " + std::string(what) + " is not a regular file");
  std::string text;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(path.string() + ": cannot read " + std::string(what));
    if (n == 0) return text;
    text.append(chunk, static_cast<std::size_t>(n));
    if (text.size() > max_bytes)  // a file still growing is bounded too
      throw std::runtime_error(path.string() + ": " + std::string(what) + " larger than " +
                               std::to_string(max_bytes) + " bytes");
  }
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  const std::size_t shown = std::min(text.size(), max_bytes);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (shown < text.size()) out += "...[" + std::to_string(text.size() - shown) + " more bytes]";
  return out;
}

bool is_plain_name(std::string_view name) {
  return !name.empty() && name.size() <= 100 && name[0] != '.' &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
             std::string_view::npos;
}

std::string format_number(double value, int digits, Notation notation) {
  const char* format = notation == Notation::Fixed ? "%.*f" : "%.*g";
  std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, digits, value)), '\0');
  std::snprintf(text.data(), text.size() + 1, format, digits, value);
  return text;
}

}  // namespace brain
