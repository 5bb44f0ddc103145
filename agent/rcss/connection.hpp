// The UDP link to rcssserver (Boost.Asio). The first datagram goes to the server's well-known
// port; the server answers from a new per-client port, which every later datagram must go to.
// Every datagram is NUL-terminated and kept below the 8192 bytes that crash rcssserver 19.
#pragma once

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rcss {

class Connection {
 public:
  // Resolves `host` (IPv4); throws std::runtime_error when it cannot.
  Connection(const std::string& host, std::uint16_t port);

  // Sends to the per-client port once the server has answered, else to the well-known port.
  // Throws std::length_error for a command of kMaxCommand bytes or more.
  void send(std::string_view command);
  // Waits up to `timeout` for a datagram from the server's address (others are dropped); the
  // first one sets the per-client port. The view is valid until the next receive().
  std::optional<std::string_view> receive(std::chrono::milliseconds timeout);
  // A datagram that has already arrived, if any: receive() without waiting (and without the
  // poll that waiting needs).
  std::optional<std::string_view> try_receive();

  std::uint16_t peer_port() const { return peer_.port(); }
  int native_handle() { return socket_.native_handle(); }  // to poll several links at once

 private:
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint server_, peer_;
  bool switched_ = false;
  std::array<char, 8192> buffer_{};
  std::string out_;
};

}  // namespace rcss
