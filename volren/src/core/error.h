// error.h - the one exception type for bad input.
//
// `where` names the file, option or line ("stent.nrrd", "--range",
// "bone.tf:3"); main() prints "volren: error: <where>: <what>" and exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace volren {

class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what)
      : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace volren
