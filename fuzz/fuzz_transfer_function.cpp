// libFuzzer: the transfer-function parser (host/volume/transfer_function.h) on arbitrary
// text. It must return a table that classification can use (every entry finite in [0, 1],
// a gradient ramp with low < high, min_opacity in [0, 1]) or throw std::runtime_error
// naming the input; anything else escaping, or a sanitizer report, is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "transfer_function.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sepia::TransferFunction tf = sepia::parse_transfer_function(text, "fuzz.json");
    if (tf.lut.size() != static_cast<size_t>(sepia::TransferFunction::kSize)) std::abort();
    for (const glm::vec4& e : tf.lut) {
      for (int i = 0; i < 4; ++i) {
        if (!(e[i] >= 0.0f && e[i] <= 1.0f)) std::abort();
      }
    }
    if (tf.gradient_modulation) {
      // classification divides by high - low (in float)
      if (!std::isfinite(tf.gradient_low) || !std::isfinite(tf.gradient_high) ||
          !(tf.gradient_high - tf.gradient_low > 0.0f))
        std::abort();
    }
    if (!(tf.min_opacity >= 0.0f && tf.min_opacity <= 1.0f)) std::abort();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz.json: ", 0) != 0) std::abort();  // names the input
  }
  return 0;
}
