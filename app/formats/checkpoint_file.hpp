// checkpoint.h5: a run's complete state, to continue it bitwise (`triax resume`).
// Layout (HDF5 1.10 file format: every metadata block, chunk indexes too, has a checksum):
//   /format_version   int64[1]   kCheckpointFormatVersion
//   /state_layout     int64[1]   the engine's kStateLayoutVersion (state_layout.hpp)
//   /layout_fingerprint int64[1] its state_layout_fingerprint() (the uint64 bits)
//   /physics_version  int64[1]   its kPhysicsVersion (physics_version.hpp)
//   /engine_version   uint8[]    text: "triax-engine physics P layout L", for people
//                                (files written before physics versions hold a digest of
//                                the engine's sources there and neither number above)
//   /config_toml      uint8[]    text: the run's config (to_toml)
//   /state/<name>     the engine's named arrays (state_archive.hpp: test/..., world/...)
//                     and the session's (session/...)
// Every dataset is chunked with the Fletcher-32 filter: a damaged one fails its read and
// is named. Nothing is held in attributes (they carry no checksum); the same values are
// repeated as attributes of / only for people reading the file with h5dump.
//
// Written atomically: to NAME.tmp, flushed, fsynced, then the current file is kept as
// <stem>_prev.h5 (hard link, so some complete checkpoint exists at every moment) and the
// new one renamed over it; the directory is fsynced.
#pragma once
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/engine_version.hpp"
#include "engine/state_archive.hpp"

namespace triax {

constexpr int64_t kCheckpointFormatVersion = 1;

// A checkpoint that cannot be used: missing, truncated, damaged (names the dataset),
// of another format or engine version. The CLI maps it to exit code 2.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `path` atomically (see above); `fill` writes the state arrays. Throws
// CheckpointError (disk full, directory not writable, ...). Returns the bytes written.
// `engine` is what the header records (this engine's; tests write another's).
size_t write_checkpoint(const std::string& path, const std::string& config_toml,
                        const std::function<void(StateWriter&)>& fill,
                        const EngineVersion& engine = EngineVersion{});

// The previous checkpoint kept beside `path` (DIR/checkpoint.h5 -> DIR/checkpoint_prev.h5).
std::string previous_checkpoint_path(const std::string& path);

class CheckpointReader : public StateReader {
 public:
  // Opens and checks the format version, the state layout version and fingerprint (both
  // must be this engine's, naming the two) and (verify) that every dataset
  // reads back (checksums); throws CheckpointError saying what is wrong. Without verify
  // only the header (versions, config) is read: the state arrays are then unavailable.
  explicit CheckpointReader(const std::string& path, bool verify = true);
  ~CheckpointReader() override;
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  const std::string& path() const;
  const std::string& engine_version() const;  // text, of the engine that wrote it
  // The engine that wrote it: layout (this engine's, once opened) and physics version (0
  // in files written before physics versions: another engine).
  const EngineVersion& engine() const;
  const std::string& config_toml() const;
  bool has(const std::string& name) const;

  size_t count(const std::string& name, ElemType type) const override;
  void get(const std::string& name, ElemType type, void* data, size_t count) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace triax
