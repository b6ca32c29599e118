// error.h - the one exception type for bad input.
//
// `where` names the file, option or line ("stent.nrrd", "--range",
// "bone.tf:3"); main() prints "volren: error: <where>: <what>" and exits 1.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace volren {

class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what)
      : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// Input text quoted in a message: control characters become '?', and text
// longer than max_len is cut and marked "...", so the message stays one line.
inline std::string printable(std::string_view s, size_t max_len = 60) {
  std::string out;
  for (char c : s.substr(0, max_len)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (s.size() > max_len) out += "...";
  return out;
}

}  // namespace volren
