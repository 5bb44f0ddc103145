// Reads the rcssserver capture transcripts in tests/rcss/fixtures (format: fixtures/README.md).
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/source_path.hpp"

namespace rcss_test {

struct Datagram {
  bool from_server;
  int cycle;
  double t_ms;
  std::string text;
};

inline std::string fixture_path(const std::string& name) {
  return test_support::source_path("tests/rcss/fixtures/") + name;
}

inline std::vector<Datagram> read_capture(const std::string& name) {
  std::ifstream in(fixture_path(name));
  if (!in) throw std::runtime_error("cannot open fixture " + name);
  std::vector<Datagram> out;
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 3 || line[0] == '#' || (line.rfind("S> ", 0) != 0 && line.rfind("C> ", 0) != 0))
      continue;
    const std::size_t a = line.find(' ', 3), b = line.find(' ', a + 1);
    Datagram d{line[0] == 'S', std::stoi(line.substr(3, a - 3)), std::stod(line.substr(a + 1, b - a - 1)),
               line.substr(b + 1)};
    for (std::size_t p; (p = d.text.find("\\n")) != std::string::npos;) d.text.replace(p, 2, "\n");
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace rcss_test
