#include "brain/text_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace brain {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open " + std::string(what));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string format_number(double value, int digits, Notation notation) {
  const char* format = notation == Notation::Fixed ? "%.*f" : "%.*g";
  std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, digits, value)), '\0');
  std::snprintf(text.data(), text.size() + 1, format, digits, value);
  return text;
}

}  // namespace brain
