// The force pass built for x86-64-v4 (engine/CMakeLists.txt sets the flags; only on x86-64).
#define TRIAX_KERNEL_NS isa_v4
#include "engine/contact_kernel_body.inc"
