// results.xdmf: an XDMF 2 description of the snapshots in results.h5, beside it, pointing
// at the same HDF5 datasets (no copy), so ParaView (XDMFReader) opens a run as two time
// series: "spheres" (points with radius, velocity, angular_velocity, displacement since the
// start of shear, rotation_rad, rolling_mobilisation: Glyph with a sphere scaled by radius)
// and "contacts" (lines between the centres with fn, rolling_ratio, sliding: Tube).
// The index is rewritten after every snapshot, so a killed run's file opens too.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"

namespace triax {

struct XdmfSnapshotEntry {
  std::string group;  // "/snapshots/000000"
  double time = 0;    // s
  int64_t step = 0;
  std::string stage;
  size_t spheres = 0, contacts = 0;
};

class XdmfIndex {
 public:
  // xdmf_path: DIR/results.xdmf; h5_name: the HDF5 file as the XDMF names it (relative to
  // the XDMF file's directory, e.g. "results.h5").
  XdmfIndex(std::string xdmf_path, std::string h5_name);
  // Records the snapshot just written as /snapshots/<NNNNNN> and rewrites the file;
  // throws std::runtime_error when it cannot be written.
  void add(const Snapshot& s);
  void add(const XdmfSnapshotEntry& e);
  const std::vector<XdmfSnapshotEntry>& entries() const { return entries_; }
  std::string document() const;

 private:
  void write() const;
  std::string path_, h5_;
  std::vector<XdmfSnapshotEntry> entries_;
};

}  // namespace triax
