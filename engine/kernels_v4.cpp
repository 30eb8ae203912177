// The step kernels built for x86-64-v4 (engine/CMakeLists.txt sets the flags; x86-64 only).
#define TRIAX_KERNEL_NS isa_v4
#include "engine/contact_kernel_body.inc"
#include "engine/integration_kernel_body.inc"
