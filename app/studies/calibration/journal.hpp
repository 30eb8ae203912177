// The calibration's journal: DIR/journal.jsonl, append-only, one JSON object per finished
// DEM test, flushed and synced as each one ends. A rerun with the same arguments reads it
// and replays the tests it already holds (matched by a hash of the complete test config and
// fidelity level) instead of running them again; a torn last line (a kill while writing)
// is ignored.
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "app/studies/calibration/evaluator.hpp"

namespace triax::studies {

struct JournalEntry {
  std::string key;        // job_key()
  std::string level;      // fidelity level
  double sigma3 = 0;      // Pa
  EvalResult result;      // the curve (eps1, q, epsv) only with target curves
  double elapsed = 0;     // s of calibration time when it finished (all sessions)
  bool previous = false;  // read from the file (an earlier session), not appended now
};

// A stable identifier of one DEM test: FNV-1a 64 of the level and the config's TOML
// (thread count excluded: it does not change the results). A packing file inside `home`
// (the calibration's folder) enters by its path relative to it, so a folder that is moved
// or copied still replays its journal; an empty home keeps the path as it is given (the
// keys of journals written before 2026-12-22).
std::string job_key(const std::string& level, const TriaxConfig& cfg,
                    const std::filesystem::path& home);

class Journal {
 public:
  // Opens (creating) `path`; reads the entries already there. `header` identifies the
  // calibration (arguments); it is written first in a new journal. Throws std::runtime_error.
  Journal(const std::string& path, const std::string& header);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const JournalEntry* find(const std::string& key) const;
  // The key of a test in this journal: job_key with the journal's folder as home.
  std::string key(const std::string& level, const TriaxConfig& cfg) const;
  // The test's entry under `key` (its key()) or, in a journal written before keys named
  // samples relative to the folder, under the key it was written with.
  const JournalEntry* find(const std::string& key, const std::string& level,
                           const TriaxConfig& cfg) const;
  void append(const JournalEntry& e);  // thread-safe; flushed and synced
  size_t size() const { return entries_.size(); }
  bool resumed() const { return resumed_; }
  bool header_matches() const { return header_matches_; }
  double last_elapsed() const { return last_elapsed_; }

 private:
  std::filesystem::path home_;
  std::FILE* f_ = nullptr;
  std::map<std::string, JournalEntry> entries_;
  bool resumed_ = false, header_matches_ = true;
  double last_elapsed_ = 0;
  std::mutex m_;
};

}  // namespace triax::studies
