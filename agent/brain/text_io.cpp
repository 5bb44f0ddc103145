#include "brain/text_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace brain {

std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open " + std::string(what));
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw std::runtime_error(path.string() + ": " + std::string(what) + " larger than " +
                               std::to_string(max_bytes) + " bytes");
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": cannot read " + std::string(what));
  return text;
}

std::string format_number(double value, int digits, Notation notation) {
  const char* format = notation == Notation::Fixed ? "%.*f" : "%.*g";
  std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, digits, value)), '\0');
  std::snprintf(text.data(), text.size() + 1, format, digits, value);
  return text;
}

}  // namespace brain
