// Option checks for the `floorwatch` subcommands.
//
// CLI11's Range and PositiveNumber compare with < and >, which NaN passes
// ("--neg-ratio nan" would be accepted); FiniteRange refuses NaN and the
// infinities as well as values out of [lo, hi].
//
//   sub->add_option("--x", x)->check(FiniteRange(0.0, 1.0));
#ifndef FLOORWATCH_CLIENT_CLI_CHECKS_H_
#define FLOORWATCH_CLIENT_CLI_CHECKS_H_

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

namespace floorwatch::cli {

// `what` names the range in messages; by default "in [lo, hi]".
inline CLI::Validator FiniteRange(double lo, double hi, std::string what = "") {
  if (what.empty()) {
    std::ostringstream w;
    w << "in [" << lo << ", " << hi << "]";
    what = w.str();
  }
  return CLI::Validator(
      [lo, hi, what](std::string& input) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(input, v) || !std::isfinite(v) || v < lo || v > hi) {
          return "Value " + input + " is not a finite number " + what;
        }
        return std::string();
      },
      "FLOAT " + what);
}

// A finite number > 0.
inline CLI::Validator FinitePositive() {
  return FiniteRange(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), "> 0");
}

}  // namespace floorwatch::cli

#endif  // FLOORWATCH_CLIENT_CLI_CHECKS_H_
