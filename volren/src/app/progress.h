// progress.h - a one-line progress bar on stderr, only when it is a terminal.
#pragma once

#include <string>

namespace volren {

class ProgressBar {
 public:
  ProgressBar(std::string label, int total);
  ~ProgressBar();  // ends the line
  void update(int done, const std::string& note = "");

 private:
  std::string label_;
  int total_;
  bool enabled_;
};

}  // namespace volren
