#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace volren {

ProgressBar::ProgressBar(std::string label, int total)
    : label_(std::move(label)), total_(total), enabled_(total > 1 && isatty(STDERR_FILENO)) {}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fputc('\n', stderr);
}

void ProgressBar::update(int done, const std::string& note) {
  if (!enabled_) return;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
  std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d %s", label_.c_str(), filled,
               "==============================", kWidth - filled, "", done, total_, note.c_str());
  std::fflush(stderr);
}

}  // namespace volren
