// libspyglass_ui.so: the debugger's web server, loaded by the shim under --ui only.
#include <memory>
#include <type_traits>
#include <string_view>

#include "ui_server.h"

namespace spy_ui {

std::string_view debugger_page();  // page.html, embedded at build time

namespace {

class WebUi final : public Server {
 public:
  WebUi(const web::WebServerConfig &config, web::WebServerHandlers handlers)
      : server_(config, std::string(debugger_page()), std::move(handlers)),
        url_(web::page_url(config.bind, server_.port(), config.token)) {}
  uint16_t port() const override { return server_.port(); }
  std::string url() const override { return url_; }
  void publish(std::string description, std::string image) override {
    server_.publish(std::move(description), std::move(image));
  }

 private:
  web::WebServer server_;
  std::string url_;
};

}  // namespace
}  // namespace spy_ui

extern "C" __attribute__((visibility("default"))) spy_ui::Server *spyglass_ui_open(web::WebServerConfig &config,
                                                                                  web::WebServerHandlers handlers,
                                                                                  std::string &error) {
  try {
    if (config.token.empty()) config.token = web::random_token();
    return new spy_ui::WebUi(config, std::move(handlers));
  } catch (const web::AddressError &e) {
    error = e.where() + ": " + e.what();
  } catch (const std::exception &e) {
    error = std::string("--ui: ") + e.what();
  }
  return nullptr;
}

static_assert(std::is_same_v<decltype(&spyglass_ui_open), spy_ui::OpenFunction>,
              "the shim finds spyglass_ui_open by its name and calls it as an OpenFunction");
