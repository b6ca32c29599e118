// fuzz_input.h - what the libFuzzer targets share: the input as a file, and
// as an argv.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fuzz {

// The input written to one file per process (the readers under test take paths).
inline const std::string& as_file(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = "/tmp/fuzz-" + std::to_string(getpid()) + suffix;
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

// NUL-separated arguments after argv[0] (at most 64 of them).
struct Argv {
  std::vector<std::string> strings;
  std::vector<char*> pointers;
  Argv(const char* program, const uint8_t* data, size_t size) {
    strings.emplace_back(program);
    std::string arg;
    for (size_t i = 0; i < size && strings.size() < 65; ++i) {
      if (data[i] == 0) {
        strings.push_back(arg);
        arg.clear();
      } else {
        arg.push_back(static_cast<char>(data[i]));
      }
    }
    if (!arg.empty() && strings.size() < 65) strings.push_back(arg);
    for (auto& s : strings) pointers.push_back(s.data());
    pointers.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(strings.size()); }
  char** argv() { return pointers.data(); }
};

}  // namespace fuzz
