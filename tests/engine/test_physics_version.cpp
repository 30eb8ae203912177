// The physics version moves with the physics: the state hash of a fixed run (the one
// `triax bench --packing assets/packings/packing_10648.txt --steps 600 --warmup 0
// --threads T` prints) is held here with the kPhysicsVersion it belongs to. If a change
// moves it, bump kPhysicsVersion and update the entry (TRIAX_UPDATE_GOLDEN=1 prints the
// new one). And the version a checkpoint records is built from numbers, not source text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/engine_version.hpp"
#include "engine/state_hash.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"
#include "physics_golden.hpp"

using namespace triax;

namespace {

// Bumped with kPhysicsVersion, by hand: the values this engine gives for the fixed run.
constexpr PhysicsGolden kGolden{1, 0xcdac61b6e934c1d7ull, 219709.05652375327};

// bench's run: the packing straight into shear at 100 kPa, 600 steps of 1e-4 s.
PhysicsGolden fixed_run(int threads) {
  TriaxConfig cfg;
  cfg.sample.packing_file = TRIAX_ASSETS_DIR "/packings/packing_10648.txt";
  cfg.test.threads = threads;
  cfg.test.dt = 1e-4;
  cfg.test.snapshot_interval = 0;
  TriaxialTest test(cfg);
  test.skip_to_shear();
  test.advance(600);
  const World& w = test.world();
  PhysicsGolden g;
  g.physics_version = kPhysicsVersion;
  g.state_hash = state_hash(w);
  g.scalar = 0.5 * (w.walls().stress(2) + w.walls().stress(3));  // axial stress, Pa
  return g;
}

}  // namespace

TEST(PhysicsVersion, FixedRunKeepsItsGoldenStateAtOneTwoAndThreeThreads) {
  const PhysicsGolden first = fixed_run(1);
  if (std::getenv("TRIAX_UPDATE_GOLDEN")) {
    std::printf("golden entry: {%lld, 0x%016llxull, %.17g}\n",
                static_cast<long long>(first.physics_version),
                static_cast<unsigned long long>(first.state_hash), first.scalar);
  }
  EXPECT_EQ(physics_golden_failure(kGolden, first), "");
  for (int threads : {2, 3}) {
    const PhysicsGolden g = fixed_run(threads);
    EXPECT_EQ(g.state_hash, first.state_hash) << threads << " threads";
    EXPECT_EQ(g.scalar, first.scalar) << threads << " threads";
  }
}

// The check itself: a moved hash under the same version fails and says to bump it; a bumped
// version fails until its golden entry is updated, then passes.
TEST(PhysicsVersion, GoldenCheckForcesABumpWhenTheStateMoves) {
  const PhysicsGolden golden{4, 0x1111222233334444ull, 2.5e5};
  EXPECT_EQ(physics_golden_failure(golden, golden), "");

  PhysicsGolden moved = golden;
  moved.state_hash = 0x1111222233334445ull;
  const std::string same_version = physics_golden_failure(golden, moved);
  EXPECT_NE(same_version.find("Bump kPhysicsVersion"), std::string::npos) << same_version;
  EXPECT_NE(same_version.find("still 4"), std::string::npos) << same_version;

  PhysicsGolden scalar_moved = golden;  // the hash alone is not all that is held
  scalar_moved.scalar = std::nextafter(2.5e5, 3e5);
  EXPECT_NE(physics_golden_failure(golden, scalar_moved), "");

  PhysicsGolden bumped = moved;
  bumped.physics_version = 5;
  const std::string stale_entry = physics_golden_failure(golden, bumped);
  EXPECT_NE(stale_entry.find("update the golden entry to {5, 0x1111222233334445ull"),
            std::string::npos)
      << stale_entry;
  const PhysicsGolden updated{5, 0x1111222233334445ull, 2.5e5};
  EXPECT_EQ(physics_golden_failure(updated, bumped), "");
}

// What a checkpoint records is made of the layout and physics numbers only: an edit of the
// engine's text that keeps both keeps the version (tests/cli/checkpoint_rebuild.sh
// rebuilds triax after such an edit and resumes an old checkpoint with it).
TEST(PhysicsVersion, EngineVersionIsBuiltFromTheNumbersNotTheSources) {
  const EngineVersion v;
  EXPECT_EQ(v.physics, kPhysicsVersion);
  EXPECT_EQ(v.state_layout, kStateLayoutVersion);
  EXPECT_EQ(v.state_layout, static_cast<int64_t>(StateLayoutVersion::Count) - 1);
  EXPECT_EQ(v.layout_fingerprint, state_layout_fingerprint());
  EXPECT_EQ(engine_version(), "triax-engine physics " + std::to_string(kPhysicsVersion) +
                                  " layout " + std::to_string(kStateLayoutVersion));
  constexpr uint64_t fingerprint = state_layout_fingerprint();  // known at compile time
  EXPECT_NE(fingerprint, 0u);
}
