// The transfer-function parser on any text: a valid function (which then
// evaluates anywhere) or an InputError.
#include <cmath>
#include <limits>
#include <sstream>

#include "classify/transfer_function.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const volren::TransferFunction tf = volren::TransferFunction::parse(in, "fuzz.tf");
    for (double v : {-1.0, 0.0, 0.25, 0.5, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
      const volren::Rgba c = tf.at(v);
      if (!(c.a >= 0 && c.a <= 1)) __builtin_trap();  // parse promised alpha in [0,1]
    }
    (void)tf.max_alpha(0.0, 1.0);
  } catch (const volren::InputError&) {
  }
  return 0;
}
