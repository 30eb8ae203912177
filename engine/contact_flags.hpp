// State bits of a contact after a step (sphere-sphere and sphere-wall).
#pragma once
#include <cstdint>

namespace triax {

enum ContactFlags : uint8_t {
  kTouching = 1,
  kSliding = 2,
  kRollingPlastic = 4,
};

}  // namespace triax
