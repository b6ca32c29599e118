// cli_checks.h - CLI11 validators the programs share.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace volren {

// NaN passes CLI::Range (every comparison with it is false), so every
// floating-point option also gets this check.
inline const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(s, v) || !std::isfinite(v)) return "expected a finite number, got '" + s + "'";
      return "";
    },
    "FINITE");

inline const CLI::Validator kPositive(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(s, v) || !std::isfinite(v) || v <= 0)
        return "expected a positive finite number, got '" + s + "'";
      return "";
    },
    "POSITIVE");

}  // namespace volren
