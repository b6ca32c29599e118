// ui_server.h - what libspyglass_ui.so offers the shim: the debugger's web server.
//
// The shim loads the library with dlopen only under --ui (SPYGLASS_UI=1), so a trace
// without it loads, runs and costs nothing of the server. The library is the project's
// web server (common/web_server) with the debugger's page embedded; what a message means
// and what a view holds is the shim's (shim/debugger.cpp). Both are built by the same
// compiler, so the interface is plain C++ behind one extern "C" entry point.
#pragma once

#include <cstdint>
#include <string>

#include "web_server.h"

namespace spy_ui {

class Server {
 public:
  virtual ~Server() = default;  // closes every connection and stops the server's thread
  virtual uint16_t port() const = 0;
  virtual std::string url() const = 0;  // the page's, with its token
  // Every client gets the newest view: its description (JSON) and its image (raw bytes).
  virtual void publish(std::string description, std::string image) = 0;
};

// Starts serving the page at / and the debugger's socket at /stream on config's address,
// with a new random token (config.token, when empty). null with `error` set to "WHERE: WHAT"
// (WHERE: --bind or --port) when the address cannot be used.
using OpenFunction = Server *(*)(web::WebServerConfig &config, web::WebServerHandlers handlers, std::string &error);
constexpr const char *kOpenSymbol = "spyglass_ui_open";

}  // namespace spy_ui
