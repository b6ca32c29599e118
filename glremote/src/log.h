// log.h - glremote's messages: one line each, on stderr, written with write(2).
#pragma once

namespace glr {

// `glremote: warning: <what>`.
void warn(const char *format, ...) __attribute__((format(printf, 1, 2)));

// `glremote: error: <what>`, then the process exits with status 1.
[[noreturn]] void fatal(const char *format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace glr
