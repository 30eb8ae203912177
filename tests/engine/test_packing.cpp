// The shared 10,648-sphere packing, equilibrated at 100 kPa by YADE with Table 2 and the
// paper's reading of eq. 6: same contacts and wall stresses here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/packing_io.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {
// The copy in the repository (assets/packings/, provenance in its README), so a fresh clone
// without ../shared runs this test.
std::string packing_path() {
  return std::string(TRIAX_ASSETS_DIR) + "/packings/packing_10648.txt";
}
}  // namespace

TEST(SharedPacking, ContactsAndWallStressesMatchTheEquilibrium) {
  ASSERT_TRUE(std::filesystem::exists(packing_path())) << "packing not found at " << packing_path();
  const Packing pk = read_packing(packing_path());
  ASSERT_EQ(pk.centers.size(), 10648u);
  World w{Material{}};
  for (size_t k = 0; k < pk.centers.size(); ++k) w.add_particle(pk.centers[k], pk.radii[k]);
  w.set_box(pk.box_lo, pk.box_hi);
  w.set_dt(1e-9);
  w.step();
  const SnapshotObservables o = w.observables();
  EXPECT_NEAR(o.contacts, 24054, 0.005 * 24054);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(w.walls().stress(k), 100e3, 1e3) << "wall " << k;
  EXPECT_NEAR(w.porosity(), 0.399, 0.001);
}

TEST(PackingFile, BadLinesAreReportedWithTheirNumber) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "triax_bad_packing.txt").string();
  {
    std::ofstream out(path);
    out << "# comment\nbox 0 1 0 1 0 1\n0.5 0.5 0.5 0.1\n0.2 0.2 oops 0.1\n";
  }
  try {
    read_packing(path);
    FAIL() << "bad line accepted";
  } catch (const PackingError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_packing(path + ".missing"), PackingError);
}
