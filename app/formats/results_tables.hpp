// The tables and attribute sets of results.h5 (layout in README-results.md) that both its
// writer and its reader follow: the /curve and walls row types, the /summary attributes,
// and the names of snapshot and fabric groups.
#pragma once
#include <cstdint>
#include <string>

#include "app/formats/hdf5/file.hpp"
#include "engine/curve.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::results {

// One /curve row: CurvePoint's members under their file names (step i64, the rest f64).
const h5::RowType& curve_row();
constexpr uint64_t kCurveChunkRows = 256;  // ~29 KiB per chunk
// Chunked by 256 rows, shuffle + deflate 4, Fletcher-32, extendible: appended row by row.
constexpr h5::Storage kCurveStorage{true, true, kCurveChunkRows, 4};

// One row of a snapshot's walls table (6 rows).
struct WallRow {
  int32_t axis, side;
  double position_m, force_n, stress_pa;
};
const h5::RowType& wall_row();

// /summary's attributes (engineering units: kPa, MPa), and back (missing ones read NaN).
void write_summary(h5::Group& g, const TestSummary& s);
TestSummary read_summary(const h5::Group& g);

// Missing attributes read as the fallback: files from older writers stay readable.
double attribute_or(const h5::Object& o, const std::string& name, double fallback);
int64_t attribute_or(const h5::Object& o, const std::string& name, int64_t fallback);
std::string text_attribute_or_empty(const h5::Object& o, const std::string& name);

std::string snapshot_name(size_t k);  // "/snapshots/000042"
// Throws ResultsError (naming `path`) unless `when` is a plain group name ("final").
void check_fabric_name(const std::string& path, const std::string& when);

}  // namespace triax::results
