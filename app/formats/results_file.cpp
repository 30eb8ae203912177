// results.h5 writer/reader (layout in README-results.md), curve.csv and summary.json.
// The HDF5 C++ API reports errors by exception; every public entry point turns them into
// ResultsError naming the file, so a bad path never aborts the program.
#include "app/formats/results_file.hpp"
#include "app/formats/snapshot_fields.hpp"

#include <H5Cpp.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "app/formats/config_file.hpp"
#include "app/formats/hdf5_integrity.hpp"

namespace triax {
namespace {

using H5::DataSet;
using H5::DataSpace;
using H5::Group;
using H5::PredType;

constexpr hsize_t kCurveChunk = 256;  // rows; ~29 KiB per chunk

// ---------- errors ----------

// A dataset that fails its read or checksum, or attributes that fail their digest: the
// message names it (guard adds the file).
struct DamagedData : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The innermost cause of the current HDF5 error ("incorrect metadata checksum ...").
std::string innermost_error() {
  const std::string stack = hdf5_error_stack();
  return stack.substr(0, stack.find("; "));
}

template <class F>
auto guard(const std::string& path, const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const DamagedData& e) {
    throw ResultsError(path + ": " + e.what());
  } catch (const H5::Exception& e) {
    std::string detail = e.getDetailMsg();
    if (detail.empty()) detail = e.getFuncName();
    throw ResultsError(path + ": " + what + ": " + detail);
  }
}

// ---------- compound row types ----------

// The file types are packed little-endian; the memory types follow the C++ structs. HDF5
// converts between them by member name, so readers in any language see the same names.
H5::CompType curve_mem_type() {
  H5::CompType t(sizeof(CurvePoint));
  t.insertMember("step", offsetof(CurvePoint, step), PredType::NATIVE_INT64);
  const std::pair<const char*, size_t> doubles[] = {
      {"time_s", offsetof(CurvePoint, time)},
      {"eps1", offsetof(CurvePoint, eps1)},
      {"epsv", offsetof(CurvePoint, epsv)},
      {"eps3", offsetof(CurvePoint, eps3)},
      {"sigma1_pa", offsetof(CurvePoint, sigma1)},
      {"sigma3_pa", offsetof(CurvePoint, sigma3)},
      {"q_pa", offsetof(CurvePoint, q)},
      {"p_pa", offsetof(CurvePoint, p)},
      {"porosity", offsetof(CurvePoint, porosity)},
      {"coordination", offsetof(CurvePoint, coordination)},
      {"unbalanced", offsetof(CurvePoint, unbalanced)},
      {"sliding_fraction", offsetof(CurvePoint, sliding_fraction)},
      {"rolling_fraction", offsetof(CurvePoint, rolling_fraction)},
  };
  for (const auto& [name, off] : doubles) t.insertMember(name, off, PredType::NATIVE_DOUBLE);
  return t;
}

H5::CompType curve_file_type() {
  const char* names[] = {"time_s",          "eps1",         "epsv",       "eps3",
                         "sigma1_pa",       "sigma3_pa",    "q_pa",       "p_pa",
                         "porosity",        "coordination", "unbalanced", "sliding_fraction",
                         "rolling_fraction"};
  H5::CompType t(8 * (1 + std::size(names)));
  t.insertMember("step", 0, PredType::STD_I64LE);
  size_t off = 8;
  for (const char* n : names) t.insertMember(n, off, PredType::IEEE_F64LE), off += 8;
  return t;
}

struct WallRow {
  int32_t axis, side;
  double position_m, force_n, stress_pa;
};

H5::CompType wall_mem_type() {
  H5::CompType t(sizeof(WallRow));
  t.insertMember("axis", offsetof(WallRow, axis), PredType::NATIVE_INT32);
  t.insertMember("side", offsetof(WallRow, side), PredType::NATIVE_INT32);
  t.insertMember("position_m", offsetof(WallRow, position_m), PredType::NATIVE_DOUBLE);
  t.insertMember("force_n", offsetof(WallRow, force_n), PredType::NATIVE_DOUBLE);
  t.insertMember("stress_pa", offsetof(WallRow, stress_pa), PredType::NATIVE_DOUBLE);
  return t;
}

H5::CompType wall_file_type() {
  H5::CompType t(size_t{32});
  t.insertMember("axis", 0, PredType::STD_I32LE);
  t.insertMember("side", 4, PredType::STD_I32LE);
  t.insertMember("position_m", 8, PredType::IEEE_F64LE);
  t.insertMember("force_n", 16, PredType::IEEE_F64LE);
  t.insertMember("stress_pa", 24, PredType::IEEE_F64LE);
  return t;
}

// ---------- attributes ----------

void replace_attr(H5::H5Object& o, const std::string& name) {
  if (o.attrExists(name)) o.removeAttr(name);
}

void put(H5::H5Object& o, const std::string& name, double v) {
  replace_attr(o, name);
  o.createAttribute(name, PredType::IEEE_F64LE, DataSpace(H5S_SCALAR))
      .write(PredType::NATIVE_DOUBLE, &v);
}

void put(H5::H5Object& o, const std::string& name, int64_t v) {
  replace_attr(o, name);
  o.createAttribute(name, PredType::STD_I64LE, DataSpace(H5S_SCALAR))
      .write(PredType::NATIVE_INT64, &v);
}

void put(H5::H5Object& o, const std::string& name, bool v) {
  replace_attr(o, name);
  const uint8_t b = v ? 1 : 0;
  o.createAttribute(name, PredType::STD_U8LE, DataSpace(H5S_SCALAR))
      .write(PredType::NATIVE_UINT8, &b);
}

void put(H5::H5Object& o, const std::string& name, const std::string& v) {
  replace_attr(o, name);
  // Fixed-length (UTF-8, its exact size): variable-length strings live in the global heap,
  // which has no checksum, and libhdf5 1.10.8 overflows a heap buffer reading a damaged
  // one (H5HG_read, found by fuzz_results). Readers read both kinds.
  H5::StrType t(PredType::C_S1, std::max<size_t>(v.size(), 1));
  t.setCset(H5T_CSET_UTF8);
  t.setStrpad(H5T_STR_NULLPAD);
  o.createAttribute(name, t, DataSpace(H5S_SCALAR)).write(t, v);
}

void put(H5::H5Object& o, const std::string& name, const std::array<double, 3>& v) {
  replace_attr(o, name);
  const hsize_t n = 3;
  o.createAttribute(name, PredType::IEEE_F64LE, DataSpace(1, &n))
      .write(PredType::NATIVE_DOUBLE, v.data());
}

// Missing attributes read as the fallback: files from older writers stay readable.
double get_double(const H5::H5Object& o, const std::string& name, double fallback) {
  if (!o.attrExists(name)) return fallback;
  double v = fallback;
  o.openAttribute(name).read(PredType::NATIVE_DOUBLE, &v);
  return v;
}

int64_t get_int(const H5::H5Object& o, const std::string& name, int64_t fallback) {
  if (!o.attrExists(name)) return fallback;
  int64_t v = fallback;
  o.openAttribute(name).read(PredType::NATIVE_INT64, &v);
  return v;
}

std::string get_string(const H5::H5Object& o, const std::string& name) {
  if (!o.attrExists(name)) return {};
  H5::Attribute a = o.openAttribute(name);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

// ---------- datasets ----------

// A dataset of `rows` x `cols` (cols == 0: one-dimensional), chunked with a Fletcher-32
// checksum (hdf5_integrity.hpp).
H5::DSetCreatPropList checksummed(int rank, const hsize_t* dims, size_t row_bytes) {
  const hid_t id = checksummed_dcpl(rank, dims, row_bytes);
  H5::DSetCreatPropList p(id);
  H5Pclose(id);
  return p;
}

void put_array(Group& g, const std::string& name, const PredType& file_type,
               const PredType& mem_type, const void* data, hsize_t rows, hsize_t cols = 0) {
  const hsize_t dims[2] = {rows, cols};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, cols};  // (a chunked empty array needs it)
  DataSpace space(cols == 0 ? 1 : 2, dims, maxdims);
  DataSet d = g.createDataSet(
      name, file_type, space,
      checksummed(cols == 0 ? 1 : 2, dims, file_type.getSize() * (cols == 0 ? 1 : cols)));
  if (rows > 0) d.write(data, mem_type);  // empty arrays: nothing to write (buffer may be null)
}

// A dataset read whose failure names the dataset and says when its checksum failed.
void read_checked(const DataSet& d, void* buf, const H5::DataType& mem, const std::string& name) {
  try {
    d.read(buf, mem);
  } catch (const H5::Exception&) {
    const std::string stack = hdf5_error_stack();
    throw DamagedData(name + (hdf5_checksum_failed(stack)
                                  ? ": damaged (Fletcher-32 checksum mismatch)"
                                  : ": cannot be read (" + stack + ")"));
  }
}

// Attributes carry no checksum: each group that holds some (/config, /summary, a
// snapshot, a fabric) gets a dataset "attributes_fnv1a" with a 64-bit FNV-1a digest of
// its attributes and those of its datasets (by name, values as read), checked on read.
constexpr const char* kDigestName = "attributes_fnv1a";

struct Fnv64 {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  void text(const std::string& s) {
    const uint64_t n = s.size();
    bytes(&n, 8);
    bytes(s.data(), s.size());
  }
};

void digest_attributes(const H5::H5Object& o, const std::string& prefix, Fnv64& f) {
  std::vector<std::string> names;
  const int n = o.getNumAttrs();
  for (int k = 0; k < n; ++k) names.push_back(o.openAttribute(static_cast<unsigned>(k)).getName());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    H5::Attribute a = o.openAttribute(name);
    f.text(prefix + name);
    const H5T_class_t cls = a.getTypeClass();
    const hssize_t count = a.getSpace().getSimpleExtentNpoints();
    if (cls == H5T_STRING) {
      std::string v;
      a.read(a.getStrType(), v);
      f.text(v);
    } else if (cls == H5T_FLOAT && count > 0 && count < 64) {
      std::vector<double> v(static_cast<size_t>(count));
      a.read(PredType::NATIVE_DOUBLE, v.data());
      f.bytes(v.data(), v.size() * 8);
    } else if (cls == H5T_INTEGER && count > 0 && count < 64) {
      std::vector<int64_t> v(static_cast<size_t>(count));
      a.read(PredType::NATIVE_INT64, v.data());
      f.bytes(v.data(), v.size() * 8);
    } else {
      f.text("?");
    }
  }
}

uint64_t group_digest(const Group& g) {
  Fnv64 f;
  digest_attributes(g, "", f);
  std::vector<std::string> children;
  for (hsize_t k = 0; k < g.getNumObjs(); ++k)
    if (g.getObjTypeByIdx(k) == H5G_DATASET) children.push_back(g.getObjnameByIdx(k));
  std::sort(children.begin(), children.end());
  for (const std::string& c : children)
    if (c != kDigestName) digest_attributes(g.openDataSet(c), c + "/", f);
  return f.h;
}

void put_digest(Group& g) {
  const uint64_t h = group_digest(g);
  if (g.nameExists(kDigestName)) g.unlink(kDigestName);
  const hsize_t one = 1;
  const hsize_t maxdims = H5S_UNLIMITED;
  g.createDataSet(kDigestName, PredType::STD_U64LE, DataSpace(1, &one, &maxdims),
                  checksummed(1, &one, 8))
      .write(&h, PredType::NATIVE_UINT64);
}

// Checks a group's digest if it has one (files from before digests have none).
void check_digest(const Group& g) {
  if (!g.nameExists(kDigestName)) return;
  DataSet d = g.openDataSet(kDigestName);
  uint64_t stored = 0;
  hsize_t n = 0;
  d.getSpace().getSimpleExtentDims(&n);
  const std::string name = g.getObjName() + "/" + kDigestName;
  if (n != 1) throw DamagedData(name + ": not a single digest");
  read_checked(d, &stored, PredType::NATIVE_UINT64, name);
  if (stored != group_digest(g))
    throw DamagedData(g.getObjName() + ": attributes damaged (their digest " + name +
                      " does not match)");
}

// Reads a rows x cols (cols == 0: 1-D) array, checking its shape.
template <class T>
std::vector<T> get_array(const Group& g, const std::string& name, const PredType& mem_type,
                         hsize_t cols, hsize_t* rows_out) {
  // A link table damaged on disk can hide a dataset: name it, not just its group.
  DataSet d;
  try {
    d = g.openDataSet(name);
  } catch (const H5::Exception&) {
    throw DamagedData(g.getObjName() + "/" + name +
                      ": cannot be opened (missing or damaged: " + innermost_error() + ")");
  }
  DataSpace space = d.getSpace();
  const int rank = space.getSimpleExtentNdims();
  hsize_t dims[2] = {0, 0};
  if (rank == 1 || rank == 2) space.getSimpleExtentDims(dims);
  const bool ok = cols == 0 ? rank == 1 : (rank == 2 && dims[1] == cols);
  if (!ok)
    throw H5::DataSetIException(
        name,
        name + ": expected " +
            (cols == 0 ? std::string("a 1-D array") : "an N x " + std::to_string(cols) + " array"));
  std::vector<T> v(dims[0] * (cols == 0 ? 1 : cols));
  if (!v.empty()) read_checked(d, v.data(), mem_type, g.getObjName() + "/" + name);
  *rows_out = dims[0];
  return v;
}

bool has_path(const H5::H5File& f, const std::string& path) {
  // nameExists needs the intermediate groups to exist: walk down one component at a time.
  std::string prefix;
  size_t pos = 1;
  while (pos <= path.size()) {
    size_t next = path.find('/', pos);
    if (next == std::string::npos) next = path.size();
    prefix = path.substr(0, next);
    if (!f.nameExists(prefix)) return false;
    pos = next + 1;
  }
  return true;
}

std::string snapshot_name(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/snapshots/%06zu", k);
  return buf;
}

void put_histogram(Group& g, const std::string& name, const Histogram& h) {
  put_array(g, name, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, h.counts.data(),
            h.counts.size());
  DataSet d = g.openDataSet(name);
  put(d, "lo", h.lo);
  put(d, "hi", h.hi);
  put(d, "quantity", h.quantity);
}

Histogram get_histogram(const Group& g, const std::string& name) {
  Histogram h;
  hsize_t n = 0;
  h.counts = get_array<double>(g, name, PredType::NATIVE_DOUBLE, 0, &n);
  DataSet d = g.openDataSet(name);
  h.lo = get_double(d, "lo", 0);
  h.hi = get_double(d, "hi", 0);
  h.quantity = get_string(d, "quantity");
  return h;
}

void check_fabric_name(const std::string& path, const std::string& when) {
  if (when.empty() || when.find('/') != std::string::npos || when == "." || when == "..")
    throw ResultsError(path + ": fabric name '" + when + "' must be a plain name (e.g. final)");
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ======================= writer =======================

struct ResultsWriter::Impl {
  std::string path;
  std::optional<H5::H5File> file;  // optional: HDF5 handles are emplaced, not assigned
  std::optional<DataSet> curve;
  H5::CompType curve_mem = curve_mem_type();
  hsize_t rows = 0;
  size_t snapshots = 0;
  ShearReference shear_reference;  // for the derived fields (snapshot_fields.hpp)
};

ResultsWriter::ResultsWriter(const std::string& path, const TriaxConfig& cfg)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  H5::Exception::dontPrint();  // errors become ResultsError, not a stack dump on stderr
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw ResultsError(path + ": cannot create: no such directory '" + dir.string() + "'");
  guard(path, "cannot create", [&] {
    // The 1.8 format: checksums on the metadata too (hdf5_integrity.hpp).
    const hid_t fapl_id = integrity_fapl();
    H5::FileAccPropList fapl(fapl_id);
    H5Pclose(fapl_id);
    impl_->file.emplace(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
  });
  guard(path, "writing /config", [&] {
    Group g = impl_->file->createGroup("/config");
    put(g, "toml", to_toml(cfg));
    for (const auto& e : config_entries(cfg))
      std::visit([&](const auto& v) { put(g, e.key, v); }, e.value);
    // The config again in a checksummed dataset (the reader's source), and the digest.
    const std::string toml = to_toml(cfg);
    put_array(g, "toml_text", PredType::STD_U8LE, PredType::NATIVE_UINT8, toml.data(), toml.size());
    put_digest(g);
  });
  guard(path, "creating /curve", [&] {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kCurveChunk;
    DataSpace space(1, &zero, &unlimited);
    H5::DSetCreatPropList props;
    props.setChunk(1, &chunk);
    props.setShuffle();
    props.setDeflate(4);
    props.setFletcher32();
    impl_->curve.emplace(impl_->file->createDataSet("/curve", curve_file_type(), space, props));
    impl_->file->createGroup("/snapshots");
    impl_->file->createGroup("/fabric");
  });
  flush();
}

ResultsWriter::~ResultsWriter() {
  try {
    if (impl_->curve) impl_->curve->close();
    if (impl_->file) impl_->file->close();
  } catch (const H5::Exception&) {
    // Nothing sensible to do in a destructor; every row was already flushed.
  }
}

const std::string& ResultsWriter::path() const {
  return impl_->path;
}

size_t ResultsWriter::snapshot_count() const {
  return impl_->snapshots;
}

void ResultsWriter::flush() {
  guard(impl_->path, "flushing", [&] { impl_->file->flush(H5F_SCOPE_GLOBAL); });
}

void ResultsWriter::append_curve(const CurvePoint& p) {
  guard(impl_->path, "appending to /curve", [&] {
    const hsize_t row = impl_->rows, n = row + 1, one = 1;
    impl_->curve->extend(&n);
    DataSpace file_space = impl_->curve->getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, &one, &row);
    DataSpace mem_space(1, &one);
    impl_->curve->write(&p, impl_->curve_mem, mem_space, file_space);
    impl_->rows = n;
    // Flushed per row so that a killed run keeps every recorded point (~µs per row).
    impl_->file->flush(H5F_SCOPE_GLOBAL);
  });
}

void ResultsWriter::write_snapshot(const Snapshot& s) {
  const std::string name = snapshot_name(impl_->snapshots);
  guard(impl_->path, "writing " + name, [&] {
    const hsize_t n = s.radii.size();
    auto check = [&](size_t got, const char* what) {
      if (got != n)
        throw ResultsError(impl_->path + ": writing " + name + ": " + what + " has " +
                           std::to_string(got) + " entries for " + std::to_string(n) + " radii");
    };
    check(s.positions.size(), "positions");
    check(s.orientations.size(), "orientations");
    check(s.velocities.size(), "velocities");
    check(s.angular_velocities.size(), "angular_velocities");
    Group g = impl_->file->createGroup(name);

    std::vector<double> buf;
    auto vec3s = [&](const std::vector<Vec3>& v, const char* dname) {
      buf.resize(3 * v.size());
      for (size_t i = 0; i < v.size(); ++i)
        for (int c = 0; c < 3; ++c) buf[3 * i + c] = v[i][c];
      put_array(g, dname, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, buf.data(), v.size(), 3);
    };
    vec3s(s.positions, "positions");
    put_array(g, "radii", PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, s.radii.data(), n);
    buf.resize(4 * n);
    for (size_t i = 0; i < n; ++i) {
      const Quat& q = s.orientations[i];
      buf[4 * i] = q.w(), buf[4 * i + 1] = q.x(), buf[4 * i + 2] = q.y(), buf[4 * i + 3] = q.z();
    }
    put_array(g, "orientations", PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, buf.data(), n, 4);
    vec3s(s.velocities, "velocities");
    vec3s(s.angular_velocities, "angular_velocities");

    Group c = g.createGroup("contacts");
    const size_t nc = s.contacts.size();
    std::vector<uint32_t> ids(nc);
    for (size_t i = 0; i < nc; ++i) ids[i] = s.contacts[i].a;
    put_array(c, "a", PredType::STD_U32LE, PredType::NATIVE_UINT32, ids.data(), nc);
    for (size_t i = 0; i < nc; ++i) ids[i] = s.contacts[i].b;
    put_array(c, "b", PredType::STD_U32LE, PredType::NATIVE_UINT32, ids.data(), nc);
    auto contact_vec3 = [&](Vec3 SnapshotContact::*m, const char* dname) {
      buf.resize(3 * nc);
      for (size_t i = 0; i < nc; ++i)
        for (int k = 0; k < 3; ++k) buf[3 * i + k] = (s.contacts[i].*m)[k];
      put_array(c, dname, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, buf.data(), nc, 3);
    };
    auto contact_scalar = [&](double SnapshotContact::*m, const char* dname) {
      buf.resize(nc);
      for (size_t i = 0; i < nc; ++i) buf[i] = s.contacts[i].*m;
      put_array(c, dname, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE, buf.data(), nc);
    };
    contact_vec3(&SnapshotContact::normal, "normal");
    contact_scalar(&SnapshotContact::fn, "fn");
    contact_vec3(&SnapshotContact::ft, "ft");
    contact_vec3(&SnapshotContact::moment, "moment");
    contact_scalar(&SnapshotContact::rolling_ratio, "rolling_ratio");
    std::vector<uint8_t> sliding(nc);
    for (size_t i = 0; i < nc; ++i) sliding[i] = s.contacts[i].sliding ? 1 : 0;
    put_array(c, "sliding", PredType::STD_U8LE, PredType::NATIVE_UINT8, sliding.data(), nc);
    // Derived fields for ParaView (results.xdmf) and Python (snapshot_fields.hpp).
    impl_->shear_reference.observe(s);
    const SnapshotFields derived = SnapshotFields::of(s, impl_->shear_reference);
    put_array(g, "displacement", PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE,
              derived.displacement.data(), n, 3);
    put_array(g, "rotation_rad", PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE,
              derived.rotation.data(), n);
    put_array(g, "rolling_mobilisation", PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE,
              derived.rolling_mobilisation.data(), n);
    put_array(c, "pairs", PredType::STD_U32LE, PredType::NATIVE_UINT32, derived.pairs.data(), nc,
              2);

    WallRow walls[6];
    for (int w = 0; w < 6; ++w)
      walls[w] = {s.walls[w].axis, s.walls[w].side, s.walls[w].position, s.walls[w].force,
                  s.walls[w].stress};
    const hsize_t six = 6;
    g.createDataSet("walls", wall_file_type(), DataSpace(1, &six), checksummed(1, &six, 32))
        .write(walls, wall_mem_type());

    put(g, "time_s", s.time);
    put(g, "stage", s.test.stage);
    put(g, "axial_strain", s.test.axial_strain);
    put(g, "volumetric_strain", s.test.volumetric_strain);
    put(g, "sigma1_pa", s.test.sigma1);
    put(g, "sigma3_pa", s.test.sigma3);
    put(g, "deviator_pa", s.test.deviator);
    put(g, "kinetic_energy_j", s.observables.kinetic_energy);
    put(g, "unbalanced_ratio", s.observables.unbalanced_ratio);
    put(g, "coordination", s.observables.coordination);
    put(g, "contacts", s.observables.contacts);
    put(g, "sliding", s.observables.sliding);
    put(g, "rolling_plastic", s.observables.rolling_plastic);
    put(g, "particles", static_cast<int64_t>(n));
    // Written last: a reader counts a snapshot only once "step" is there (complete).
    put(g, "step", s.step);
    put_digest(g);
    impl_->file->flush(H5F_SCOPE_GLOBAL);
  });
  ++impl_->snapshots;
}

void ResultsWriter::write_fabric(const std::string& when, const Fabric& f) {
  check_fabric_name(impl_->path, when);
  const std::string name = "/fabric/" + when;
  guard(impl_->path, "writing " + name, [&] {
    if (impl_->file->nameExists(name)) impl_->file->unlink(name);  // rewritten, not appended
    Group g = impl_->file->createGroup(name);
    put_histogram(g, "elevation", f.elevation);
    put_histogram(g, "azimuth", f.azimuth);
    put_histogram(g, "radius", f.radius);
    put_histogram(g, "normal_force", f.normal_force);
    put_digest(g);
    impl_->file->flush(H5F_SCOPE_GLOBAL);
  });
}

void ResultsWriter::write_summary(const TestSummary& s) {
  guard(impl_->path, "writing /summary", [&] {
    if (impl_->file->nameExists("/summary")) impl_->file->unlink("/summary");
    Group g = impl_->file->createGroup("/summary");
    const MacroParameters& m = s.macro;
    put(g, "sigma3_kpa", s.sigma3 / 1e3);
    put(g, "young_modulus_mpa", m.young_modulus / 1e6);
    put(g, "secant_modulus_1pct_mpa", m.secant_modulus_1pct / 1e6);
    put(g, "poisson_ratio", m.poisson_ratio);
    put(g, "peak_friction_angle_deg", m.peak_friction_deg);
    put(g, "dilatancy_angle_deg", m.dilatancy_deg);
    put(g, "peak_deviator_kpa", m.peak_deviator / 1e3);
    put(g, "axial_strain_at_peak", m.axial_strain_at_peak);
    put(g, "characteristic_axial_strain", m.characteristic_strain);
    put(g, "characteristic_volumetric_strain", m.characteristic_epsv);
    put(g, "initial_porosity", s.initial_porosity);
    put(g, "particles", s.particles);
    put(g, "steps", s.steps);
    put(g, "wall_seconds", s.wall_seconds);
    put(g, "status", s.status);
    if (!s.notes.empty()) put(g, "notes", s.notes);
    put_digest(g);
    impl_->file->flush(H5F_SCOPE_GLOBAL);
  });
}

// ======================= reader =======================

struct ResultsReader::Impl {
  std::string path;
  std::optional<H5::H5File> file;
};

ResultsReader::ResultsReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  H5::Exception::dontPrint();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ResultsError(path + ": no such file");
  guard(path, "cannot open", [&] {
    if (!H5::H5File::isHdf5(path)) throw ResultsError(path + ": not an HDF5 file");
    impl_->file.emplace(path, H5F_ACC_RDONLY);
  });
}

ResultsReader::~ResultsReader() {
  try {
    if (impl_->file) impl_->file->close();
  } catch (const H5::Exception&) {
  }
}

std::string ResultsReader::config_toml() const {
  return guard(impl_->path, "reading /config", [&] {
    Group g = impl_->file->openGroup("/config");
    check_digest(g);
    if (!g.nameExists("toml_text")) return get_string(g, "toml");  // older files
    hsize_t n = 0;
    const std::vector<char> t = get_array<char>(g, "toml_text", PredType::NATIVE_CHAR, 0, &n);
    return std::string(t.begin(), t.end());
  });
}

TriaxConfig ResultsReader::config() const {
  try {
    return parse_config(config_toml(), impl_->path + ":/config");
  } catch (const ConfigError& e) {
    throw ResultsError(impl_->path + ": /config: " + e.what());
  }
}

std::vector<CurvePoint> ResultsReader::curve() const {
  return guard(impl_->path, "reading /curve", [&] {
    DataSet d = impl_->file->openDataSet("/curve");
    DataSpace space = d.getSpace();
    if (space.getSimpleExtentNdims() != 1)
      throw ResultsError(impl_->path + ": /curve is not a 1-D table");
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    std::vector<CurvePoint> rows(n);
    if (n > 0) read_checked(d, rows.data(), curve_mem_type(), "/curve");
    return rows;
  });
}

std::optional<TestSummary> ResultsReader::summary() const {
  return guard(impl_->path, "reading /summary", [&]() -> std::optional<TestSummary> {
    if (!impl_->file->nameExists("/summary")) return std::nullopt;
    Group g = impl_->file->openGroup("/summary");
    check_digest(g);
    TestSummary s;
    MacroParameters& m = s.macro;
    s.sigma3 = get_double(g, "sigma3_kpa", kNaN) * 1e3;
    m.young_modulus = get_double(g, "young_modulus_mpa", kNaN) * 1e6;
    m.secant_modulus_1pct = get_double(g, "secant_modulus_1pct_mpa", kNaN) * 1e6;
    m.poisson_ratio = get_double(g, "poisson_ratio", kNaN);
    m.peak_friction_deg = get_double(g, "peak_friction_angle_deg", kNaN);
    m.dilatancy_deg = get_double(g, "dilatancy_angle_deg", kNaN);
    m.peak_deviator = get_double(g, "peak_deviator_kpa", kNaN) * 1e3;
    m.axial_strain_at_peak = get_double(g, "axial_strain_at_peak", kNaN);
    m.characteristic_strain = get_double(g, "characteristic_axial_strain", kNaN);
    m.characteristic_epsv = get_double(g, "characteristic_volumetric_strain", kNaN);
    s.initial_porosity = get_double(g, "initial_porosity", kNaN);
    s.particles = get_int(g, "particles", 0);
    s.steps = get_int(g, "steps", 0);
    s.wall_seconds = get_double(g, "wall_seconds", kNaN);
    s.status = get_string(g, "status");
    return s;
  });
}

size_t ResultsReader::snapshot_count() const {
  return guard(impl_->path, "reading /snapshots", [&] {
    size_t k = 0;
    if (!impl_->file->nameExists("/snapshots")) return k;
    // Count complete snapshots in order; a run killed mid-snapshot leaves one without "step".
    while (impl_->file->nameExists(snapshot_name(k)) &&
           impl_->file->openGroup(snapshot_name(k)).attrExists("step"))
      ++k;
    return k;
  });
}

Snapshot ResultsReader::snapshot(size_t k) const {
  const size_t count = snapshot_count();
  if (k >= count)
    throw ResultsError(impl_->path + ": snapshot " + std::to_string(k) + " out of range (" +
                       std::to_string(count) + " stored)");
  const std::string name = snapshot_name(k);
  return guard(impl_->path, "reading " + name, [&] {
    Group g = impl_->file->openGroup(name);
    check_digest(g);
    Snapshot s;
    hsize_t n = 0, rows = 0;
    s.radii = get_array<double>(g, "radii", PredType::NATIVE_DOUBLE, 0, &n);
    auto shape_error = [&](const std::string& what) {
      return ResultsError(impl_->path + ": " + name + "/" + what + " does not match radii (" +
                          std::to_string(n) + " particles)");
    };
    auto vec3s = [&](const Group& grp, const char* dname, hsize_t expect, const std::string& rel) {
      std::vector<double> v = get_array<double>(grp, dname, PredType::NATIVE_DOUBLE, 3, &rows);
      if (rows != expect) throw shape_error(rel);
      std::vector<Vec3> out(rows);
      for (size_t i = 0; i < rows; ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      return out;
    };
    s.positions = vec3s(g, "positions", n, "positions");
    std::vector<double> q = get_array<double>(g, "orientations", PredType::NATIVE_DOUBLE, 4, &rows);
    if (rows != n) throw shape_error("orientations");
    s.orientations.resize(n);
    for (size_t i = 0; i < n; ++i)
      s.orientations[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    s.velocities = vec3s(g, "velocities", n, "velocities");
    s.angular_velocities = vec3s(g, "angular_velocities", n, "angular_velocities");

    Group c = g.openGroup("contacts");
    hsize_t nc = 0;
    std::vector<uint32_t> a = get_array<uint32_t>(c, "a", PredType::NATIVE_UINT32, 0, &nc);
    auto scalars = [&](const char* dname) {
      std::vector<double> v = get_array<double>(c, dname, PredType::NATIVE_DOUBLE, 0, &rows);
      if (rows != nc) throw shape_error(std::string("contacts/") + dname);
      return v;
    };
    std::vector<uint32_t> b = get_array<uint32_t>(c, "b", PredType::NATIVE_UINT32, 0, &rows);
    if (rows != nc) throw shape_error("contacts/b");
    std::vector<Vec3> normal = vec3s(c, "normal", nc, "contacts/normal");
    std::vector<double> fn = scalars("fn");
    std::vector<Vec3> ft = vec3s(c, "ft", nc, "contacts/ft");
    std::vector<Vec3> moment = vec3s(c, "moment", nc, "contacts/moment");
    std::vector<double> ratio = scalars("rolling_ratio");
    std::vector<uint8_t> sliding =
        get_array<uint8_t>(c, "sliding", PredType::NATIVE_UINT8, 0, &rows);
    if (rows != nc) throw shape_error("contacts/sliding");
    s.contacts.resize(nc);
    for (size_t i = 0; i < nc; ++i)
      s.contacts[i] = {a[i], b[i], normal[i], fn[i], ft[i], moment[i], ratio[i], sliding[i] != 0};

    DataSet wd = g.openDataSet("walls");
    hsize_t nw = 0;
    wd.getSpace().getSimpleExtentDims(&nw);
    if (nw != 6) throw ResultsError(impl_->path + ": " + name + "/walls must have 6 rows");
    WallRow walls[6];
    read_checked(wd, walls, wall_mem_type(), name + "/walls");
    for (int w = 0; w < 6; ++w)
      s.walls[w] = {walls[w].axis, walls[w].side, walls[w].position_m, walls[w].force_n,
                    walls[w].stress_pa};

    s.step = get_int(g, "step", 0);
    s.time = get_double(g, "time_s", 0);
    s.test.stage = get_string(g, "stage");
    s.test.axial_strain = get_double(g, "axial_strain", 0);
    s.test.volumetric_strain = get_double(g, "volumetric_strain", 0);
    s.test.sigma1 = get_double(g, "sigma1_pa", 0);
    s.test.sigma3 = get_double(g, "sigma3_pa", 0);
    s.test.deviator = get_double(g, "deviator_pa", 0);
    s.observables.kinetic_energy = get_double(g, "kinetic_energy_j", 0);
    s.observables.unbalanced_ratio = get_double(g, "unbalanced_ratio", 0);
    s.observables.coordination = get_double(g, "coordination", 0);
    s.observables.contacts = get_int(g, "contacts", 0);
    s.observables.sliding = get_int(g, "sliding", 0);
    s.observables.rolling_plastic = get_int(g, "rolling_plastic", 0);
    return s;
  });
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

// Walks `group` (its links by name), reading every dataset and checking every digest;
// the first damaged object is named.
void verify_group(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  if (H5Literate_by_name(file, group.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name,
                         &names, H5P_DEFAULT) < 0)
    throw DamagedData(group + ": its metadata is damaged (" + innermost_error() + ")");
  for (const std::string& n : names) {
    const std::string path = (group == "/" ? "/" : group + "/") + n;
    H5O_info_t info;
    if (H5Oget_info_by_name2(file, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
      throw DamagedData(path + ": its metadata is damaged (" + innermost_error() + ")");
    if (info.type == H5O_TYPE_GROUP) {
      verify_group(file, path);
    } else if (info.type == H5O_TYPE_DATASET) {
      const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
      if (d < 0) throw DamagedData(path + ": its metadata is damaged (" + innermost_error() + ")");
      const hid_t t = H5Dget_type(d), space = H5Dget_space(d);
      const hssize_t count = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
      const size_t size = t >= 0 ? H5Tget_size(t) : 0;
      bool ok = count >= 0 && size > 0 && static_cast<double>(count) * size < 64e9;
      std::string why = ok ? "" : "implausible shape or type";
      if (ok && count > 0) {
        why = implausible_storage(d, static_cast<double>(count) * static_cast<double>(size));
        ok = why.empty();
      }
      if (ok && count > 0) {
        std::vector<unsigned char> buf(static_cast<size_t>(count) * size);
        ok = H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
        if (!ok) {
          const std::string stack = hdf5_error_stack();
          why = hdf5_checksum_failed(stack) && stack.find("Fletcher") != std::string::npos
                    ? "Fletcher-32 checksum mismatch"
                    : stack.substr(0, stack.find("; "));
        }
      }
      if (space >= 0) H5Sclose(space);
      if (t >= 0) H5Tclose(t);
      H5Dclose(d);
      if (!ok) throw DamagedData(path + ": damaged (" + why + ")");
    }
  }
}
}  // namespace

void ResultsReader::verify() const {
  guard(impl_->path, "checking", [&] {
    verify_group(impl_->file->getId(), "/");
    // Attribute digests, group by group (the walk above has read every dataset).
    std::vector<std::string> groups{"/config", "/summary"};
    if (impl_->file->nameExists("/fabric")) {
      Group f = impl_->file->openGroup("/fabric");
      for (hsize_t k = 0; k < f.getNumObjs(); ++k)
        groups.push_back("/fabric/" + f.getObjnameByIdx(k));
    }
    for (size_t k = 0; impl_->file->nameExists(snapshot_name(k)); ++k)
      groups.push_back(snapshot_name(k));
    for (const std::string& g : groups)
      if (impl_->file->nameExists(g)) check_digest(impl_->file->openGroup(g));
  });
  // The walk sees only what the link tables list: a damaged one can hide a dataset that
  // the readers below expect. Run them too, so that whatever verify() passes can be read.
  (void)config();
  (void)curve();
  (void)summary();
  for (const char* when : {"isotropic", "final"}) (void)fabric(when);
  for (size_t k = 0; k < snapshot_count(); ++k) (void)snapshot(k);
}

std::optional<Fabric> ResultsReader::fabric(const std::string& when) const {
  check_fabric_name(impl_->path, when);
  const std::string name = "/fabric/" + when;
  return guard(impl_->path, "reading " + name, [&]() -> std::optional<Fabric> {
    if (!has_path(*impl_->file, name)) return std::nullopt;
    Group g = impl_->file->openGroup(name);
    check_digest(g);
    Fabric f;
    f.elevation = get_histogram(g, "elevation");
    f.azimuth = get_histogram(g, "azimuth");
    f.radius = get_histogram(g, "radius");
    f.normal_force = get_histogram(g, "normal_force");
    return f;
  });
}

// ======================= text outputs =======================

namespace {

std::string csv_number(double x) {
  if (std::isnan(x)) return "nan";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest text that reads back exactly
  return std::string(buf, res.ptr);
}

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void write_curve_csv(const std::string& path, const std::vector<CurvePoint>& curve) {
  std::string out =
      "step,time_s,eps1,epsv,eps3,sigma1_kpa,sigma3_kpa,q_kpa,p_kpa,porosity,coordination,"
      "unbalanced,sliding_fraction,rolling_fraction\n";
  for (const CurvePoint& p : curve) {
    out += std::to_string(p.step);
    for (double x :
         {p.time, p.eps1, p.epsv, p.eps3, p.sigma1 / 1e3, p.sigma3 / 1e3, p.q / 1e3, p.p / 1e3,
          p.porosity, p.coordination, p.unbalanced, p.sliding_fraction, p.rolling_fraction})
      out += ',' + csv_number(x);
    out += '\n';
  }
  write_text_file(path, out);
}

namespace {
nlohmann::ordered_json summary_object(const TestSummary& s) {
  const MacroParameters& m = s.macro;
  nlohmann::ordered_json j;
  j["sigma3_kpa"] = number_or_null(s.sigma3 / 1e3);
  j["young_modulus_mpa"] = number_or_null(m.young_modulus / 1e6);
  j["secant_modulus_1pct_mpa"] = number_or_null(m.secant_modulus_1pct / 1e6);
  j["poisson_ratio"] = number_or_null(m.poisson_ratio);
  j["peak_friction_angle_deg"] = number_or_null(m.peak_friction_deg);
  j["dilatancy_angle_deg"] = number_or_null(m.dilatancy_deg);
  j["peak_deviator_kpa"] = number_or_null(m.peak_deviator / 1e3);
  j["axial_strain_at_peak"] = number_or_null(m.axial_strain_at_peak);
  j["characteristic_axial_strain"] = number_or_null(m.characteristic_strain);
  j["characteristic_volumetric_strain"] = number_or_null(m.characteristic_epsv);
  j["initial_porosity"] = number_or_null(s.initial_porosity);
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["wall_seconds"] = number_or_null(s.wall_seconds);
  j["status"] = s.status;
  if (!s.notes.empty()) j["notes"] = s.notes;
  return j;
}
}  // namespace

std::string summary_json(const TestSummary& s) {
  return summary_object(s).dump(2) + "\n";
}

std::string envelope_json(const CoulombEnvelope& e, double wall_seconds,
                          const std::vector<TestSummary>& tests) {
  nlohmann::ordered_json j;
  j["friction_angle_deg"] = number_or_null(e.friction_angle_deg);
  j["rms_misfit_kpa"] = number_or_null(e.rms_misfit / 1e3);
  j["wall_seconds"] = number_or_null(wall_seconds);
  j["tests"] = nlohmann::ordered_json::array();
  for (const TestSummary& s : tests) j["tests"].push_back(summary_object(s));
  return j.dump(2) + "\n";
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ResultsError(path + ": cannot write: " + std::strerror(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw ResultsError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace triax
