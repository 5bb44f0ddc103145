#include "rcss/connection.hpp"

#include <poll.h>

#include <sys/socket.h>

#include <boost/asio/ip/address.hpp>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "rcss/commands.hpp"

namespace rcss {

namespace asio = boost::asio;
using asio::ip::udp;

Connection::Connection(const std::string& host, std::uint16_t port) : socket_(io_) {
  boost::system::error_code ec;
  udp::resolver resolver(io_);
  const auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
  if (ec || results.empty()) throw std::runtime_error("cannot resolve host '" + host + "': " + ec.message());
  server_ = peer_ = *results.begin();
  socket_.open(udp::v4());
  socket_.bind(udp::endpoint(udp::v4(), 0));
}

void Connection::send(std::string_view command) {
  if (command.size() >= kMaxCommand)
    throw std::length_error("command of " + std::to_string(command.size()) + " bytes not sent");
  out_.assign(command);
  out_.push_back('\0');
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(out_), peer_, 0, ec);
  if (ec) throw std::runtime_error("send to rcssserver failed: " + ec.message());
}

std::optional<std::string_view> Connection::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto text = try_receive()) return text;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd fd{socket_.native_handle(), POLLIN, 0};
    const int r = ::poll(&fd, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) return std::nullopt;  // a signal: let the caller look
    if (r < 0) throw std::runtime_error("poll failed");
  }
}

std::optional<std::string_view> Connection::try_receive() {
  for (;;) {
    // recvfrom itself: Asio's receive on a blocking socket would wait where this must not
    udp::endpoint from;
    socklen_t size = static_cast<socklen_t>(from.capacity());
    const ssize_t n =
        ::recvfrom(socket_.native_handle(), buffer_.data(), buffer_.size(), MSG_DONTWAIT, from.data(), &size);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return std::nullopt;
      if (errno == EINTR || errno == ECONNREFUSED) continue;  // a refused earlier send: consumed
      throw std::runtime_error(std::string("receive from rcssserver failed: ") + std::strerror(errno));
    }
    from.resize(size);
    if (from.address() != server_.address()) continue;
    if (switched_ && from != peer_) continue;
    if (!switched_) {
      peer_ = from;
      switched_ = true;
    }
    std::string_view text(buffer_.data(), static_cast<std::size_t>(n));
    while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
    return text;
  }
}

}  // namespace rcss
