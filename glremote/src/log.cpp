// log.cpp - one whole line per message, in one write(2), so threads never interleave.
#include "log.h"

#include <unistd.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace glr {
namespace {

void emit(const char *kind, const char *format, va_list args) {
    char line[1024];
    int n = std::snprintf(line, sizeof line, "glremote: %s: ", kind);
    n += std::vsnprintf(line + n, sizeof line - n - 1, format, args);
    if (n > static_cast<int>(sizeof line) - 2) n = sizeof line - 2;
    line[n++] = '\n';
    ssize_t ignored = write(STDERR_FILENO, line, n);
    (void)ignored;
}

}  // namespace

void warn(const char *format, ...) {
    va_list args;
    va_start(args, format);
    emit("warning", format, args);
    va_end(args);
}

void fatal(const char *format, ...) {
    va_list args;
    va_start(args, format);
    emit("error", format, args);
    va_end(args);
    std::_Exit(1);
}

}  // namespace glr
