// The step kernels' portable build, and the choice among the instruction-set builds.
#include "engine/contact_kernel.hpp"
#include "engine/integration_kernel.hpp"
#include "engine/isa.hpp"

#define TRIAX_KERNEL_NS isa_baseline
#include "engine/contact_kernel_body.inc"
#include "engine/integration_kernel_body.inc"
#undef TRIAX_KERNEL_NS

namespace triax {

#if defined(TRIAX_X86_LEVELS)
namespace isa_v3 {  // kernels_v3.cpp, built with -march=x86-64-v3
ContactKernel contact_kernel_entry(ContactLaw law);
IntegrationKernel integration_kernel_entry();
}  // namespace isa_v3
namespace isa_v4 {  // kernels_v4.cpp, built with -march=x86-64-v4
ContactKernel contact_kernel_entry(ContactLaw law);
IntegrationKernel integration_kernel_entry();
}  // namespace isa_v4
#endif

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::V3:
      return "x86-64-v3";
    case Isa::V4:
      return "x86-64-v4";
    default:
      return "baseline";
  }
}

std::optional<Isa> parse_isa(std::string_view name) {
  if (name == "baseline") return Isa::Baseline;
  if (name == "v3" || name == "x86-64-v3") return Isa::V3;
  if (name == "v4" || name == "x86-64-v4") return Isa::V4;
  return std::nullopt;
}

bool isa_supported(Isa isa) {
  switch (isa) {
    case Isa::Baseline:
      return true;
#if defined(TRIAX_X86_LEVELS)
    case Isa::V3:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2");
    case Isa::V4:
      return isa_supported(Isa::V3) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd");
#endif
    default:
      return false;
  }
}

Isa best_isa() {
  if (isa_supported(Isa::V4)) return Isa::V4;
  if (isa_supported(Isa::V3)) return Isa::V3;
  return Isa::Baseline;
}

ContactKernel contact_kernel(Isa isa, ContactLaw law) {
#if defined(TRIAX_X86_LEVELS)
  if (isa == Isa::V4 && isa_supported(isa)) return isa_v4::contact_kernel_entry(law);
  if (isa == Isa::V3 && isa_supported(isa)) return isa_v3::contact_kernel_entry(law);
#endif
  (void)isa;
  return isa_baseline::contact_kernel_entry(law);
}

IntegrationKernel integration_kernel(Isa isa) {
#if defined(TRIAX_X86_LEVELS)
  if (isa == Isa::V4 && isa_supported(isa)) return isa_v4::integration_kernel_entry();
  if (isa == Isa::V3 && isa_supported(isa)) return isa_v3::integration_kernel_entry();
#endif
  (void)isa;
  return isa_baseline::integration_kernel_entry();
}

}  // namespace triax
