// web_server.h - the project's HTTP and WebSocket server (Boost.Beast), for a browser
// page that a tool serves itself (volren --serve's viewer).
//
// It serves exactly two things: the one embedded page at "/" and the frame
// stream at "/stream" (a WebSocket). It never opens a file. Every request
// must carry the token when one is set (?token=...), and a WebSocket's
// Origin, when the browser sends one, must be this server, so another site
// open in the same browser cannot steer it.
//
// Clients: the oldest connected one steers, the others watch; when the
// steering client leaves, the next oldest steers. Each client gets the
// newest frame only: while it is still receiving one, newer frames replace
// the one waiting, so a slow client never slows the renderer or the others.
// Connections beyond max_connections are closed as they arrive, so idle
// ones cannot use up the process's file descriptors.
//
// The server runs on its own thread; publish() may be called from any.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace web {

// The address cannot be used: where ("--bind" or "--port", the options that name it) and what.
class AddressError : public std::runtime_error {
 public:
  AddressError(std::string where, const std::string& what) : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

struct WebServerConfig {
  std::string name = "web_server";  // the Server header of its responses
  std::string bind = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port (see WebServer::port)
  std::string token;     // empty: none required
  size_t max_clients = 16;      // of the frame stream
  size_t max_connections = 64;  // open TCP connections, streams included
  size_t max_message_bytes = 1024;
  // Each client's kernel send buffer (SO_SNDBUF; Linux doubles it). Fixed
  // rather than autotuned, which grows it to megabytes: frames queued there
  // cannot be replaced by newer ones, so a slow client would see seconds-old
  // frames. 256 KiB still keeps a 1 ms LAN busy at 250 MB/s.
  int send_buffer_bytes = 256 * 1024;
};

// What the server does with one client message.
struct ClientReply {
  enum class Action { none, notice, close } action = Action::none;
  std::string text;  // the notice to send, or the close reason
};

struct WebServerHandlers {
  // The first message a new client gets.
  std::function<std::string(bool steering)> hello;
  // The message telling a client that it steers now.
  std::function<std::string(bool steering)> role;
  // One text message of a client (binary ones close it); called on the
  // server's thread.
  std::function<ClientReply(const std::string& text, bool steering)> message;
};

// 128 random bits as 32 hex digits: a page's token.
std::string random_token();
// The URL a browser opens: http://BIND:PORT/?token=TOKEN (an IPv6 address in brackets; no
// query without a token).
std::string page_url(const std::string& bind, uint16_t port, const std::string& token);

class WebServer {
 public:
  // Binds and starts listening; throws AddressError("--bind"/"--port", ...)
  // when the address cannot be used.
  WebServer(const WebServerConfig& config, std::string page, WebServerHandlers handlers);
  ~WebServer();  // closes every connection and stops the thread
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  uint16_t port() const;  // the port bound
  // Sends a frame to every client: its description (text), then its image
  // (binary). New clients get the last frame published: the last publish() called, from
  // whichever thread.
  void publish(std::string description, std::string image);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<uint64_t> published_{0};  // publish() calls, to keep their order
};

}  // namespace web
