// The farm as `triax calibrate` uses it: in-memory batches of candidate configs, results in
// order with their macro parameters, failures recorded, the stop flag.
#include <gtest/gtest.h>

#include <thread>

#include "app/formats/config_file.hpp"
#include "app/studies/farm.hpp"
#include "app/studies/sample_cache.hpp"
#include "engine/triaxial_test.hpp"

using namespace triax;
using namespace triax::studies;

namespace {
TriaxConfig tiny(std::vector<std::string> sets) {
  std::vector<std::string> s = {"sample.count=300",         "sample.size_m=[0.616,1.232,0.616]",
                                "sample.porosity=0.45",     "test.axial_strain_max=0.01",
                                "test.snapshot_interval=0", "test.threads=1"};
  s.insert(s.end(), sets.begin(), sets.end());
  return parse_config("", "tiny", s);
}

TestSummary direct(const TriaxConfig& c) {
  TriaxialTest t(c);
  while (t.advance(1000)) {
  }
  return t.summary();
}
}  // namespace

TEST(SampleKey, SharedOnlyWhereGenerationIsTheSame) {
  const TriaxConfig a = tiny({});
  EXPECT_EQ(sample_key(a), sample_key(tiny({"material.beta=0", "material.mu_deg=20",
                                            "test.sigma3_kpa=300", "test.threads=2"})));
  EXPECT_NE(sample_key(a), sample_key(tiny({"material.kn_pa=5e8"})));
  EXPECT_NE(sample_key(a), sample_key(tiny({"sample.seed=2"})));
  EXPECT_NE(sample_key(a), sample_key(tiny({"material.damping=0.2"})));
}

TEST(LocalFarm, BatchInMemoryResultsInOrderFailuresRecorded) {
  std::vector<FarmJob> jobs(3);
  jobs[0].id = 10;
  jobs[0].config = tiny({"test.sigma3_kpa=200"});
  jobs[1].id = 11;
  jobs[1].config = tiny({"test.max_isotropic_steps=50"});  // cannot reach sigma3
  jobs[2].id = 12;
  jobs[2].config = tiny({"material.beta=0"});  // shares the sample of job 10
  FarmOptions o;
  o.jobs = 2;
  auto farm = make_local_farm(o);
  EXPECT_TRUE(farm->is_root());
  EXPECT_EQ(farm->workers(), 2);
  const auto caller = std::this_thread::get_id();
  int finished = 0, points = 0;
  FarmEvents ev;
  ev.on_finished = [&](const FarmResult&) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    ++finished;
  };
  ev.on_point = [&](int64_t, const CurvePoint&) { ++points; };
  const auto r = farm->run(jobs, ev);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(finished, 3);
  EXPECT_EQ(r[0].id, 10);
  EXPECT_EQ(r[0].status, JobStatus::Done) << r[0].error;
  EXPECT_EQ(r[1].status, JobStatus::Failed);
  EXPECT_NE(r[1].error.find("isotropic compression did not reach"), std::string::npos);
  EXPECT_EQ(r[2].status, JobStatus::Done) << r[2].error;
  EXPECT_EQ(static_cast<size_t>(points), r[0].curve.size() + r[1].curve.size() + r[2].curve.size());
  // The same bits as the test run on its own (job 2 started from job 0's shared sample).
  for (size_t k : {size_t{0}, size_t{2}}) {
    const TestSummary d = direct(jobs[k].config);
    EXPECT_EQ(r[k].summary.macro.young_modulus, d.macro.young_modulus);
    EXPECT_EQ(r[k].summary.macro.peak_deviator, d.macro.peak_deviator);
    EXPECT_EQ(r[k].summary.steps, d.steps);
  }
  EXPECT_GT(r[0].summary.macro.peak_deviator, r[2].summary.macro.peak_deviator);  // beta
}

TEST(LocalFarm, StopLeavesJobsPending) {
  std::atomic<bool> stop{true};
  FarmOptions o;
  o.jobs = 2;
  o.stop = &stop;
  auto farm = make_local_farm(o);
  std::vector<FarmJob> jobs(2);
  jobs[0].config = jobs[1].config = tiny({});
  jobs[1].id = 1;
  const auto r = farm->run(jobs);
  ASSERT_EQ(r.size(), 2u);
  for (const auto& x : r) EXPECT_EQ(x.status, JobStatus::Pending);
}

TEST(Farm, WithoutMpirunTheLocalBackEnd) {
  if (launched_by_mpi()) GTEST_SKIP() << "started by mpirun";
  FarmOptions o;
  o.jobs = 3;
  auto farm = make_farm(o);
  EXPECT_EQ(farm->workers(), 3);
  EXPECT_NE(farm->describe().find("local"), std::string::npos);
}
