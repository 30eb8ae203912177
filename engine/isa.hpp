// Instruction sets the step kernels are built for (x86-64 micro-architecture levels), and
// which of them this CPU runs. The kernels (contact_kernel.hpp, integration_kernel.hpp) are
// compiled once per level and picked at run time: the binary stays portable.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace triax {

enum class Isa : uint8_t {
  Baseline,  // SSE2, any x86-64 (or the generic build elsewhere)
  V3,        // x86-64-v3: AVX2
  V4,        // x86-64-v4: AVX-512
};
const char* isa_name(Isa isa);
std::optional<Isa> parse_isa(std::string_view name);  // "baseline", "v3", "v4"
bool isa_supported(Isa isa);                          // built, and this CPU runs it
Isa best_isa();

}  // namespace triax
