// libFuzzer target: measurement-model files (TOML and the equations in them), parsed and, when
// they parse, evaluated once at the estimates.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto m = accelcal::uncertainty::parse_model_file(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    std::vector<double> x;
    for (const auto& in : m.inputs) x.push_back(in.value);
    (void)m.function()(std::span<const double>(x));
  } catch (const accelcal::Error&) {
  }
  return 0;
}
