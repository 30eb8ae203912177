// The fidelity levels of a calibration and their samples (common random numbers: each
// level's sample is generated once, by frictionless growth from the base config, and every
// candidate starts from it, kept in DIR/samples/):
//   screen_elastic / screen   a smaller sample (--screen-count spheres, the box scaled by the
//                             cube root of the count: same porosity, radii, slenderness)
//   full_elastic / full       the config's own sample (or its packing file)
// "elastic" levels shear only to elastic_strain (1 %): enough for E and nu. Without a
// screening sample the screen levels are the full ones; when only E and nu are targeted the
// full-strain levels are the elastic ones (a shear to 1 % is the first part of the longer
// one, step for step). When a sample.* key is free (porosity), each candidate grows its own
// sample, once per distinct value, with the level's seed, count and box.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/studies/calibration/log.hpp"
#include "engine/triaxial_config.hpp"

namespace triax::studies::calibration {

struct Level {
  std::string name;      // screen_elastic, screen, full_elastic, full
  bool elastic = false;  // shear only to elastic_strain: E and nu, no peak
  bool full = false;     // the config's own sample
  std::string packing;   // the level's prepared sample (common to every candidate)
  // When a sample.* key is free: the level's generation (base material, the level's count
  // and box) that each candidate's sample values are put into; packing is then unused.
  std::string sample_name;  // "screen" or "full"
  SampleConfig sample;
};

struct LevelSettings {
  int64_t screen_count = -1;             // -1: count / 5 when >= 1000, 0: none
  double elastic_strain = 0.01;          // the elastic levels' shear
  int threads_per_test = 0;              // 0: the config's
  int growth_threads = 0;                // a sample's growth (0: threads_per_test)
  bool need_strength = true;             // false: the full-strain levels are the elastic ones
  std::vector<std::string> sample_keys;  // free sample.* keys
  // The full-strain levels end each shear once the peak and the steepest dilatancy are
  // behind (test.stop_past_peak): ~2/3 of the steps for the same phi and psi. Off when a
  // target curve is compared to the end of the shear.
  bool stop_past_peak = true;
};

class Levels {
 public:
  // Samples go to dir/samples/; `reuse` keeps one already there (a resumed calibration).
  Levels(const TriaxConfig& base, LevelSettings settings, std::filesystem::path dir, bool reuse,
         Log log);
  // Prepares the levels' samples (the full one, then the screening one if it can be made).
  void prepare();

  const Level& screen_elastic() const { return screen_elastic_; }
  const Level& screen() const { return screen_; }
  const Level& full_elastic() const { return full_elastic_; }
  const Level& full() const { return full_; }
  bool screening() const { return screening_; }
  int64_t screen_count() const { return screen_count_; }
  // The test config of a candidate at level L: `applied` (the base with the candidate's
  // values) on the level's sample and shear, without snapshots.
  // Throws SimulationError when the level's sample for these values cannot be grown.
  TriaxConfig config(const Level& L, const TriaxConfig& applied);
  // The packing a candidate with these values starts from at level L (the level's own, or
  // the one grown for its sample values); throws SimulationError as config() does.
  std::string sample_path(const Level& L, const TriaxConfig& applied);
  // Whether L's sample for these values can be grown (grows it when not yet tried).
  bool reaches(const Level& L, const TriaxConfig& applied);
  // The level of the same shear on the config's own sample (L itself when it is full).
  const Level& above(const Level& L) const { return L.elastic ? full_elastic_ : full_; }
  // L when it reaches these values, else the level above (which may fail in turn).
  const Level& reachable(const Level& L, const TriaxConfig& applied);
  // The free sample.* keys' values of every sample L's generation has (its own, grown, or
  // reused from an earlier session), in LevelSettings::sample_keys order.
  std::vector<std::vector<double>> grown(const Level& L) const;
  const std::vector<std::string>& sample_keys() const { return set_.sample_keys; }
  // Samples grown by this session (a failed growth counts: it was tried), and failed.
  int growths() const { return growths_; }
  int failed_growths() const { return static_cast<int>(failed_.size()); }

 private:
  std::string prepare_sample(const std::string& name, const TriaxConfig& cfg);
  // The level's sample for these values of the free sample.* keys.
  std::string candidate_sample(const Level& L, const TriaxConfig& applied);
  int threads() const;
  int growth_threads() const;

  TriaxConfig base_;
  LevelSettings set_;
  std::filesystem::path dir_;
  bool reuse_;
  Log log_;
  Level screen_elastic_, screen_, full_elastic_, full_;
  bool screening_ = false;
  int64_t screen_count_ = 0;
  std::map<std::string, std::string> samples_;  // candidate sample name -> packing path
  std::map<std::string, std::vector<std::vector<double>>> grown_;  // generation -> values
  std::map<std::string, std::string> failed_;  // sample name -> why it could not be grown
  int growths_ = 0;
};

}  // namespace triax::studies::calibration
