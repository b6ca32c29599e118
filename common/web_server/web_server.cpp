#include "web_server.h"

// Boost 1.74's Asio uses std::exchange without including <utility>.
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <fcntl.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <exception>
#include <list>
#include <optional>
#include <random>
#include <string_view>
#include <thread>


namespace web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr auto kRequestTimeout = std::chrono::seconds(10);  // a client that stops mid-request
constexpr size_t kMaxRequestHeader = 8192;

struct Frame {
  std::string description, image;
  uint64_t order;  // in the order publish() was called
};
using FramePtr = std::shared_ptr<const Frame>;

std::string_view path_of(beast::string_view target) {
  return std::string_view(target.data(), target.size()).substr(0, target.find('?'));
}

// The value of token= in a request target's query, or "".
std::string query_token(beast::string_view whole) {
  const std::string_view target(whole.data(), whole.size());
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view part = query.substr(0, amp);
    if (part.substr(0, 6) == "token=") return std::string(part.substr(6));
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return "";
}

// Compares every byte, so the time taken says nothing about a guess.
bool same_secret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

// Asio opens sockets without FD_CLOEXEC: a program that execs (a traced one, under spyglass
// --ui) must not hand its listening socket or its clients' connections to the new image.
void close_on_exec(int fd) { fcntl(fd, F_SETFD, fcntl(fd, F_GETFD) | FD_CLOEXEC); }

using Request = http::request<http::string_body>;

http::response<http::string_body> plain_response(const std::string& server, const Request& req, http::status status,
                                                 const std::string& text) {
  http::response<http::string_body> res{status, req.version()};
  res.set(http::field::server, server);
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(false);
  res.body() = text + "\n";
  res.prepare_payload();
  return res;
}

}  // namespace

// Handlers capture `this`: stop() joins the thread before the Impl goes.
class WebServer::Impl {
 public:
  class HttpSession;
  class StreamSession;

  Impl(const WebServerConfig& config, std::string page, WebServerHandlers handlers)
      : config_(config), page_(std::move(page)), handlers_(std::move(handlers)), acceptor_(ioc_) {
    beast::error_code ec;
    tcp::resolver resolver(ioc_);
    const auto endpoints = resolver.resolve(config.bind, std::to_string(config.port), tcp::resolver::passive, ec);
    if (ec || endpoints.empty()) throw AddressError("--bind", "cannot resolve '" + config.bind + "': " + ec.message());
    const tcp::endpoint endpoint = endpoints.begin()->endpoint();
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) close_on_exec(acceptor_.native_handle());
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec)
      throw AddressError("--port", "cannot listen on " + config.bind + ":" + std::to_string(config.port) + ": " +
                                     ec.message());
    port_ = acceptor_.local_endpoint().port();
  }

  void start() {
    accept();
    thread_ = std::thread([this] { ioc_.run(); });
  }

  void stop() {
    ioc_.stop();
    if (thread_.joinable()) thread_.join();
  }

  uint16_t port() const { return port_; }

  void publish(FramePtr frame);

 private:
  friend class HttpSession;
  friend class StreamSession;

  void accept();

  bool token_ok(const Request& req) const {
    return config_.token.empty() || same_secret(query_token(req.target()), config_.token);
  }

  void joined(const std::shared_ptr<StreamSession>& s);
  void left(StreamSession* s);

  // One in a count for as long as it lives (moved: the new owner holds it).
  class Counted {
   public:
    explicit Counted(size_t& count) : count_(&count) { ++*count_; }
    Counted(Counted&& other) noexcept : count_(std::exchange(other.count_, nullptr)) {}
    Counted& operator=(Counted&&) = delete;
    ~Counted() {
      if (count_) --*count_;
    }

   private:
    size_t* count_;
  };

  // Before ioc_: sessions still queued there end after it.
  size_t connections_ = 0;      // held by whichever session owns the socket
  size_t stream_sessions_ = 0;  // streams joined or in their handshake
  net::io_context ioc_{1};
  WebServerConfig config_;
  std::string page_;
  WebServerHandlers handlers_;
  tcp::acceptor acceptor_;
  uint16_t port_ = 0;
  std::list<std::shared_ptr<StreamSession>> streams_;  // oldest first: the first one steers
  FramePtr last_frame_;
  std::thread thread_;
};

// One client of the frame stream.
class WebServer::Impl::StreamSession : public std::enable_shared_from_this<StreamSession> {
 public:
  // Counted from here, before the handshake completes, so that a burst of
  // upgrades cannot pass the client limit together.
  StreamSession(Impl& server, beast::tcp_stream&& stream, Counted&& connection)
      : server_(server), connection_(std::move(connection)), ws_(std::move(stream)) {}

  void accept(Request req) {
    beast::get_lowest_layer(ws_).expires_never();  // the WebSocket's own timeouts (pings) take over
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [name = server_.config_.name](websocket::response_type& res) { res.set(http::field::server, name); }));
    ws_.read_message_max(server_.config_.max_message_bytes);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      self->server_.joined(self);
      self->read();
      self->pump();
    });
  }

  void set_steering(bool steering) { steering_ = steering; }
  bool steering() const { return steering_; }

  void send_text(std::string text) {
    texts_.push_back(std::move(text));
    pump();
  }

  // The newest frame replaces one still waiting.
  void offer(FramePtr frame) {
    waiting_ = std::move(frame);
    pump();
  }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    // Closed, timed out, or a protocol error (Beast closes an oversized
    // message with 1009 itself): this client is gone.
    if (ec) return end();
    if (!ws_.got_text()) return close(websocket::close_code::policy_error, "binary messages are not accepted");
    const std::string text = beast::buffers_to_string(in_.data());
    in_.consume(in_.size());
    ClientReply reply;
    try {
      reply = server_.handlers_.message(text, steering_);
    } catch (const std::exception& e) {
      reply = {ClientReply::Action::close, e.what()};
    }
    if (reply.action == ClientReply::Action::close) return close(websocket::close_code::policy_error, reply.text);
    if (reply.action == ClientReply::Action::notice) send_text(reply.text);
    read();
  }

  void close(websocket::close_code code, std::string reason) {
    if (closing_) return;
    closing_ = true;
    close_reason_ = websocket::close_reason(code, reason.substr(0, 123));
    if (!writing_) start_close();
  }

  void start_close() {
    writing_ = true;
    ws_.async_close(close_reason_, [self = shared_from_this()](beast::error_code) { self->end(); });
  }

  void end() {
    if (ended_) return;
    ended_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
    if (open_) server_.left(this);
  }

  // Writes what is due, one message at a time: the image of a frame whose
  // description went out, then texts, then the newest frame.
  void pump() {
    if (writing_ || ended_ || !open_) return;
    if (closing_) return start_close();
    if (sending_) {
      write(false, net::buffer(sending_->image), [this] { sending_.reset(); });
    } else if (!texts_.empty()) {
      current_text_ = std::move(texts_.front());
      texts_.pop_front();
      write(true, net::buffer(current_text_), [] {});
    } else if (waiting_) {
      sending_ = std::move(waiting_);
      waiting_.reset();
      write(true, net::buffer(sending_->description), [] {});
    }
  }

  template <typename Done>
  void write(bool text, net::const_buffer data, Done done) {
    writing_ = true;
    ws_.text(text);
    ws_.async_write(data, [self = shared_from_this(), done](beast::error_code ec, size_t) {
      self->writing_ = false;
      if (ec) return self->end();
      done();
      self->pump();
    });
  }

  Impl& server_;
  Counted connection_, client_{server_.stream_sessions_};  // in both limits
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  std::deque<std::string> texts_;
  std::string current_text_;
  FramePtr waiting_, sending_;
  websocket::close_reason close_reason_;
  bool open_ = false, writing_ = false, closing_ = false, ended_ = false, steering_ = false;
};

// One HTTP connection: the page, or the upgrade to the frame stream.
class WebServer::Impl::HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Impl& server, tcp::socket&& socket)
      : server_(server), connection_(server.connections_), stream_(std::move(socket)) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(kMaxRequestHeader);
    parser_->body_limit(0);  // a GET has no body
    stream_.expires_after(kRequestTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec) return;  // closed, timed out or malformed: the connection ends
    Request req = parser_->release();
    const std::string& name = server_.config_.name;
    if (req.method() != http::verb::get) return refuse(req, http::status::method_not_allowed, name + " serves GET only");
    if (!server_.token_ok(req)) return refuse(req, http::status::forbidden, "missing or wrong token");
    if (websocket::is_upgrade(req)) return upgrade(std::move(req));
    const std::string_view path = path_of(req.target());
    if (path == "/stream") return refuse(req, http::status::upgrade_required, "/stream is a WebSocket");
    if (path != "/" && path != "/index.html")
      return refuse(req, http::status::not_found, name + " serves / and /stream only");
    http::response<http::string_body> res{http::status::ok, req.version()};
    res.set(http::field::server, server_.config_.name);
    res.set(http::field::content_type, "text/html; charset=utf-8");
    res.set(http::field::cache_control, "no-store");
    // The page runs only its own inline script and talks only to this server.
    res.set("Content-Security-Policy",
            "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src blob:; "
            "connect-src 'self'; frame-ancestors 'none'");
    res.set("X-Content-Type-Options", "nosniff");
    res.set("Referrer-Policy", "no-referrer");  // the token is in the URL
    res.keep_alive(req.keep_alive());
    res.body() = server_.page_;
    res.prepare_payload();
    respond(std::move(res));
  }

  void refuse(const Request& req, http::status status, const std::string& why) {
    respond(plain_response(server_.config_.name, req, status, why));
  }

  void upgrade(Request req) {
    if (path_of(req.target()) != "/stream") return refuse(req, http::status::not_found, "the frame stream is /stream");
    const std::string origin(req[http::field::origin]), host(req[http::field::host]);
    if (!origin.empty() && origin != "http://" + host && origin != "https://" + host)
      return refuse(req, http::status::forbidden, "a page of another origin may not connect");
    if (server_.stream_sessions_ >= server_.config_.max_clients)
      return refuse(req, http::status::service_unavailable, "too many clients");
    std::make_shared<StreamSession>(server_, std::move(stream_), std::move(connection_))->accept(std::move(req));
  }

  void respond(http::response<http::string_body> res) {
    auto shared = std::make_shared<http::response<http::string_body>>(std::move(res));
    http::async_write(stream_, *shared, [self = shared_from_this(), shared](beast::error_code ec, size_t) {
      if (ec || !shared->keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  Impl& server_;
  Counted connection_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void WebServer::Impl::accept() {
  acceptor_.async_accept(ioc_, [this](beast::error_code ec, tcp::socket s) {
    if (!ec && connections_ >= config_.max_connections) {
      s.close(ec);  // full: this one goes at once
    } else if (!ec) {
      close_on_exec(s.native_handle());
      // A frame is two messages: without this, Nagle's algorithm holds the
      // image back until the description's ACK, which is delayed (40 ms).
      s.set_option(tcp::no_delay(true), ec);
      s.set_option(net::socket_base::send_buffer_size(config_.send_buffer_bytes), ec);
      std::make_shared<HttpSession>(*this, std::move(s))->read();
    }
    if (acceptor_.is_open()) accept();
  });
}

// Posted handlers may run in another order than publish() was called: one posted from the
// server's own thread (a message handler's) waits in its private queue until the handler
// returns, behind those other threads posted meanwhile. The newest by call order wins.
void WebServer::Impl::publish(FramePtr frame) {
  net::post(ioc_, [this, frame] {
    if (last_frame_ && frame->order < last_frame_->order) return;
    last_frame_ = frame;
    for (auto& s : streams_) s->offer(frame);
  });
}

void WebServer::Impl::joined(const std::shared_ptr<StreamSession>& s) {
  s->set_steering(streams_.empty());
  streams_.push_back(s);
  s->send_text(handlers_.hello(s->steering()));
  if (last_frame_) s->offer(last_frame_);
}

void WebServer::Impl::left(StreamSession* s) {
  const bool was_steering = s->steering();
  streams_.remove_if([s](const auto& p) { return p.get() == s; });
  if (was_steering && !streams_.empty()) {
    streams_.front()->set_steering(true);
    streams_.front()->send_text(handlers_.role(true));
  }
}

std::string random_token() {
  std::random_device random;
  std::string t;
  char hex[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(random()));
    t += hex;
  }
  return t;
}

std::string page_url(const std::string& bind, uint16_t port, const std::string& token) {
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  return "http://" + host + ":" + std::to_string(port) + "/" + (token.empty() ? "" : "?token=" + token);
}

WebServer::WebServer(const WebServerConfig& config, std::string page, WebServerHandlers handlers)
    : impl_(std::make_unique<Impl>(config, std::move(page), std::move(handlers))) {
  impl_->start();
}

WebServer::~WebServer() { impl_->stop(); }

uint16_t WebServer::port() const { return impl_->port(); }

void WebServer::publish(std::string description, std::string image) {
  const uint64_t order = published_.fetch_add(1, std::memory_order_relaxed);
  impl_->publish(std::make_shared<const Frame>(Frame{std::move(description), std::move(image), order}));
}

}  // namespace web
