// launch_error.h - the one error type of the project's launchers (spyglass, glremote).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

// A bad input: the launcher prints `<tool>: error: <message>` and exits with `status`.
class LauncherError : public std::runtime_error {
  public:
    explicit LauncherError(const std::string &message, int status = 2)
        : std::runtime_error(message), status_(status) {}
    int status() const { return status_; }

  private:
    int status_;
};

// Throws LauncherError("<what>: <why>").
[[noreturn]] void fail(std::string_view what, std::string_view why, int status = 2);
