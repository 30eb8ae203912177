// Checkpoint and resume, bitwise: a test stopped at random steps of each stage
// (generation, isotropic, shear), saved, restored into a fresh TriaxialTest and run on
// gives the uninterrupted run's state hash, its every curve row and every state array,
// for 1 and 2 threads before and after (and crossed). The random steps come from a seed
// printed by the test (TRIAX_CHECKPOINT_SEED repeats a run).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>

#include "engine/state_archive.hpp"
#include "engine/state_hash.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {

// The CLI tests' tiny sample: 300 spheres of the paper's sizes, sheared to 1.5 %.
TriaxConfig tiny(int threads) {
  TriaxConfig c;
  c.sample.count = 300;
  c.sample.size = Vec3(0.616, 1.232, 0.616);
  c.sample.porosity = 0.45;
  c.sample.seed = 7;
  c.test.axial_strain_max = 0.015;
  c.test.snapshot_interval = 0;
  c.test.threads = threads;
  return c;
}

// 300 spheres fit in one block of the default grain: a small grain makes two threads
// really split the pass (deferred slots, handoffs) as a large sample does.
void split_finely(TriaxialTest& t) {
  t.world().set_parallel_grain(16);
}

struct Reference {
  uint64_t hash = 0;
  std::vector<CurvePoint> curve;
  MemoryArchive final_state;
  std::map<Stage, std::pair<int64_t, int64_t>> stage_steps;  // [first, last] step per stage
};

// Runs to the end; at each of `stops` (ascending steps) saves the state.
Reference run_through(int threads, const std::vector<int64_t>& stops,
                      std::vector<MemoryArchive>* saved) {
  Reference ref;
  TriaxialTest t(tiny(threads));
  split_finely(t);
  size_t next = 0;
  while (true) {
    const int64_t now = t.world().step_count();
    if (!ref.stage_steps.count(t.stage())) ref.stage_steps[t.stage()] = {now, now};
    ref.stage_steps[t.stage()].second = now;
    if (next < stops.size() && stops[next] == now) {
      saved->emplace_back();
      t.save_state(saved->back());
      ++next;
    }
    // Step by step where the stages' extents are wanted, else up to the next stop.
    const int64_t chunk = saved == nullptr ? 1 : next < stops.size() ? stops[next] - now : 1000;
    if (!t.advance(std::max<int64_t>(chunk, 1))) break;
  }
  EXPECT_EQ(t.stage(), Stage::Done) << t.progress().message;
  EXPECT_EQ(next, stops.size()) << "a stop step was never reached";
  ref.hash = state_hash(t.world());
  ref.curve = t.curve();
  t.save_state(ref.final_state);
  return ref;
}

void expect_same_curve(const std::vector<CurvePoint>& a, const std::vector<CurvePoint>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k)
    EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(CurvePoint)), 0) << "curve row " << k;
}

std::vector<std::string> state_differences(const MemoryArchive& a, const MemoryArchive& b) {
  std::vector<std::string> d;
  for (const std::string& name : MemoryArchive::differences(a, b))
    if (name != "test/wall_seconds") d.push_back(name);  // a clock, not the state
  return d;
}

}  // namespace

TEST(Checkpoint, ResumesBitwiseFromRandomStepsOfEveryStage) {
  // First the uninterrupted run, to know where the stages are.
  const Reference plain = run_through(1, {}, nullptr);
  ASSERT_TRUE(plain.stage_steps.count(Stage::Generation) &&
              plain.stage_steps.count(Stage::Isotropic) && plain.stage_steps.count(Stage::Shear));
  uint64_t seed = std::random_device{}();
  if (const char* s = std::getenv("TRIAX_CHECKPOINT_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::printf("  [checkpoint] seed %llu (TRIAX_CHECKPOINT_SEED=%llu repeats it)\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::vector<int64_t> stops;
  for (Stage s : {Stage::Generation, Stage::Isotropic, Stage::Shear}) {
    const auto [first, last] = plain.stage_steps.at(s);
    std::printf("  [checkpoint] %s: steps %lld..%lld, stops at", stage_name(s),
                static_cast<long long>(first), static_cast<long long>(last));
    for (int k = 0; k < 3; ++k) {
      stops.push_back(first + static_cast<int64_t>(rng() % uint64_t(last - first + 1)));
      std::printf(" %lld", static_cast<long long>(stops.back()));
    }
    std::printf("\n");
  }
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());

  std::vector<MemoryArchive> saved1, saved2;
  const Reference ref1 = run_through(1, stops, &saved1);
  const Reference ref2 = run_through(2, stops, &saved2);
  // Saving changes nothing, and the state is the same at any thread count.
  EXPECT_EQ(ref1.hash, plain.hash);
  EXPECT_EQ(ref2.hash, plain.hash);
  expect_same_curve(ref1.curve, plain.curve);
  expect_same_curve(ref2.curve, plain.curve);
  ASSERT_EQ(saved1.size(), stops.size());
  ASSERT_EQ(saved2.size(), stops.size());
  for (size_t k = 0; k < stops.size(); ++k)
    EXPECT_TRUE(state_differences(saved1[k], saved2[k]).empty())
        << "saved at step " << stops[k]
        << " with 1 and 2 threads: " << state_differences(saved1[k], saved2[k]).front();

  // Each saved state resumed with one pair of thread counts (before, after), in turn:
  // every pair in every stage's three stops but one.
  int resumed = 0;
  for (size_t k = 0; k < stops.size(); ++k) {
    {
      {
        const int before = 1 + int(k % 2), after = 1 + int(k / 2 % 2);
        const MemoryArchive& state = before == 1 ? saved1[k] : saved2[k];
        std::unique_ptr<TriaxialTest> t = TriaxialTest::restore(tiny(after), state);
        if (after == 2) split_finely(*t);
        ASSERT_EQ(t->world().step_count(), stops[k]);
        while (t->advance(1000)) {
        }
        ASSERT_EQ(t->stage(), Stage::Done) << t->progress().message;
        EXPECT_EQ(state_hash(t->world()), plain.hash)
            << "resumed at step " << stops[k] << ", threads " << before << " -> " << after;
        expect_same_curve(t->curve(), plain.curve);
        MemoryArchive end;
        t->save_state(end);
        const std::vector<std::string> d = state_differences(end, ref1.final_state);
        EXPECT_TRUE(d.empty()) << "resumed at step " << stops[k] << ": " << d.front() << " differs";
        ++resumed;
      }
    }
  }
  std::printf("  [checkpoint] %d resumed runs, final state hash %016llx\n", resumed,
              static_cast<unsigned long long>(plain.hash));
}

TEST(Checkpoint, RestoreRefusesMissingOrInconsistentState) {
  TriaxialTest t(tiny(1));
  t.advance(300);
  MemoryArchive good;
  t.save_state(good);
  // Every array is needed: dropping any one is refused with its name.
  for (const auto& [name, array] : good.arrays()) {
    MemoryArchive bad;
    for (const auto& [n2, a2] : good.arrays())
      if (n2 != name) bad.put(n2, a2.type, a2.bytes.data(), a2.count);
    try {
      TriaxialTest::restore(tiny(1), bad);
      ADD_FAILURE() << "restored without " << name;
    } catch (const StateError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  // A pair list out of range, an id that is not a permutation, a wrong type.
  auto changed = [&](const std::string& name, auto mutate) {
    MemoryArchive bad;
    for (const auto& [n2, a2] : good.arrays()) {
      std::vector<unsigned char> bytes = a2.bytes;
      if (n2 == name) mutate(bytes);
      bad.put(n2, a2.type, bytes.data(), a2.count);
    }
    return bad;
  };
  const MemoryArchive pairs = changed("world/contacts/j", [](std::vector<unsigned char>& b) {
    ASSERT_GE(b.size(), 4u);
    const uint32_t far = 1u << 30;
    std::memcpy(b.data(), &far, 4);
  });
  EXPECT_THROW(TriaxialTest::restore(tiny(1), pairs), StateError);
  const MemoryArchive ids = changed("world/particles/id", [](std::vector<unsigned char>& b) {
    std::memcpy(b.data() + 4, b.data(), 4);  // two slots with one id
  });
  EXPECT_THROW(TriaxialTest::restore(tiny(1), ids), StateError);
  MemoryArchive typed = good;
  typed.put("world/dt", ElemType::I64, good.arrays().at("world/dt").bytes.data(), 1);
  EXPECT_THROW(TriaxialTest::restore(tiny(1), typed), StateError);
  // The intact one restores.
  EXPECT_NO_THROW(TriaxialTest::restore(tiny(1), good));
}

// The state layout's counts (state_layout.hpp, in its fingerprint) are what save_state
// writes: an array added or a length changed without touching them fails here.
TEST(Checkpoint, StateHoldsTheArraysItsLayoutCounts) {
  TriaxialTest t(tiny(1));
  while (t.curve().size() < 3 && t.advance(500)) {
  }
  ASSERT_GE(t.curve().size(), 3u);
  MemoryArchive world, all;
  t.world().save_state(world, "world");
  t.save_state(all);
  EXPECT_EQ(world.arrays().size(), kWorldStateArrays);
  EXPECT_EQ(all.arrays().size(), kWorldStateArrays + kTestStateArrays);
  EXPECT_EQ(all.arrays().at("test/config_test").count, kTestConfigDoubles);
  EXPECT_EQ(all.arrays().at("test/material").count, kMaterialStateDoubles);
  EXPECT_EQ(all.arrays().at("world/walls/position").count, kStateWalls);
  EXPECT_EQ(all.arrays().at("test/curve/values").count,
            kCurvePointDoubles * all.arrays().at("test/curve/step").count);
}
