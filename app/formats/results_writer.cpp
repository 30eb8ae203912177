// results.h5 writer (layout in README-results.md): every HDF5 failure becomes a
// ResultsError naming the file, so a bad path never aborts the program.
#include <filesystem>
#include <optional>
#include <variant>

#include "app/formats/config_file.hpp"
#include "app/formats/hdf5/easy.hpp"
#include "app/formats/results_checksums.hpp"
#include "app/formats/results_error.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/results_tables.hpp"
#include "app/formats/snapshot_fields.hpp"

namespace triax {

using h5::Mode;
using results::guard;

struct ResultsWriter::Impl {
  std::string path;
  std::optional<h5::File> file;
  std::optional<h5::Appender> curve;
  size_t snapshots = 0;
  ShearReference shear_reference;  // for the derived fields (snapshot_fields.hpp)
};

ResultsWriter::ResultsWriter(const std::string& path, const TriaxConfig& cfg)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw ResultsError(path + ": cannot create: no such directory '" + dir.string() + "'");
  // The 1.8 format: checksums on the metadata too (hdf5/integrity.hpp).
  guard(path, "cannot create",
        [&] { impl_->file.emplace(h5::File::create(path, h5::Format::V18)); });
  guard(path, "writing /config", [&] {
    h5::Group g = impl_->file->create_group("/config");
    const std::string toml = to_toml(cfg);
    g.set_attribute("toml", toml);
    for (const auto& e : config_entries(cfg))
      std::visit([&](const auto& v) { g.set_attribute(e.key, v); }, e.value);
    // The config again in a checksummed dataset (the reader's source), and the digest.
    h5::write_text(g, "toml_text", toml, Mode::Create);
    results::put_digest(g);
  });
  guard(path, "creating /curve", [&] {
    impl_->curve.emplace(impl_->file->create_dataset("/curve", results::curve_row(), {0},
                                                     results::kCurveStorage, Mode::Create),
                         results::curve_row());
    impl_->file->create_group("/snapshots");
    impl_->file->create_group("/fabric");
  });
  flush();
}

// The handles close quietly; every row was already flushed.
ResultsWriter::~ResultsWriter() = default;

const std::string& ResultsWriter::path() const {
  return impl_->path;
}

size_t ResultsWriter::snapshot_count() const {
  return impl_->snapshots;
}

void ResultsWriter::flush() {
  guard(impl_->path, "flushing", [&] { impl_->file->flush(); });
}

void ResultsWriter::append_curve(const CurvePoint& p) {
  guard(impl_->path, "appending to /curve", [&] {
    impl_->curve->append(&p, 1);
    // Flushed per row so that a killed run keeps every recorded point (~µs per row).
    impl_->file->flush();
  });
}

namespace {

void put_vec3s(h5::Node& g, const char* name, const std::vector<Vec3>& v,
               std::vector<double>& buf) {
  buf.resize(3 * v.size());
  for (size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c) buf[3 * i + c] = v[i][c];
  h5::write(g, name, std::span<const double>(buf), 3, Mode::Create);
}

template <class T>
void put(h5::Node& g, const char* name, const std::vector<T>& v) {
  h5::write(g, name, std::span<const T>(v), Mode::Create);
}

void put_contacts(h5::Group& c, const std::vector<SnapshotContact>& contacts,
                  std::vector<double>& buf) {
  const size_t nc = contacts.size();
  std::vector<uint32_t> ids(nc);
  for (size_t i = 0; i < nc; ++i) ids[i] = contacts[i].a;
  put(c, "a", ids);
  for (size_t i = 0; i < nc; ++i) ids[i] = contacts[i].b;
  put(c, "b", ids);
  std::vector<Vec3> v(nc);
  auto vec3 = [&](Vec3 SnapshotContact::*m, const char* name) {
    for (size_t i = 0; i < nc; ++i) v[i] = contacts[i].*m;
    put_vec3s(c, name, v, buf);
  };
  auto scalar = [&](double SnapshotContact::*m, const char* name) {
    buf.resize(nc);
    for (size_t i = 0; i < nc; ++i) buf[i] = contacts[i].*m;
    put(c, name, buf);
  };
  vec3(&SnapshotContact::normal, "normal");
  scalar(&SnapshotContact::fn, "fn");
  vec3(&SnapshotContact::ft, "ft");
  vec3(&SnapshotContact::moment, "moment");
  scalar(&SnapshotContact::rolling_ratio, "rolling_ratio");
  std::vector<uint8_t> sliding(nc);
  for (size_t i = 0; i < nc; ++i) sliding[i] = contacts[i].sliding ? 1 : 0;
  put(c, "sliding", sliding);
}

}  // namespace

void ResultsWriter::write_snapshot(const Snapshot& s) {
  const std::string name = results::snapshot_name(impl_->snapshots);
  guard(impl_->path, "writing " + name, [&] {
    const size_t n = s.radii.size();
    auto check = [&](size_t got, const char* what) {
      if (got != n)
        throw ResultsError(impl_->path + ": writing " + name + ": " + what + " has " +
                           std::to_string(got) + " entries for " + std::to_string(n) + " radii");
    };
    check(s.positions.size(), "positions");
    check(s.orientations.size(), "orientations");
    check(s.velocities.size(), "velocities");
    check(s.angular_velocities.size(), "angular_velocities");
    h5::Group g = impl_->file->create_group(name);

    std::vector<double> buf;
    put_vec3s(g, "positions", s.positions, buf);
    put(g, "radii", s.radii);
    buf.resize(4 * n);
    for (size_t i = 0; i < n; ++i) {
      const Quat& q = s.orientations[i];
      buf[4 * i] = q.w(), buf[4 * i + 1] = q.x(), buf[4 * i + 2] = q.y(), buf[4 * i + 3] = q.z();
    }
    h5::write(g, "orientations", std::span<const double>(buf), 4, Mode::Create);
    put_vec3s(g, "velocities", s.velocities, buf);
    put_vec3s(g, "angular_velocities", s.angular_velocities, buf);

    h5::Group c = g.create_group("contacts");
    put_contacts(c, s.contacts, buf);
    // Derived fields for ParaView (results.xdmf) and Python (snapshot_fields.hpp).
    impl_->shear_reference.observe(s);
    const SnapshotFields derived = SnapshotFields::of(s, impl_->shear_reference);
    h5::write(g, "displacement", std::span<const double>(derived.displacement), 3, Mode::Create);
    put(g, "rotation_rad", derived.rotation);
    put(g, "rolling_mobilisation", derived.rolling_mobilisation);
    h5::write(c, "pairs", std::span<const uint32_t>(derived.pairs), 2, Mode::Create);

    results::WallRow walls[6];
    for (int w = 0; w < 6; ++w)
      walls[w] = {s.walls[w].axis, s.walls[w].side, s.walls[w].position, s.walls[w].force,
                  s.walls[w].stress};
    h5::write_rows(g, "walls", walls, 6, results::wall_row(), Mode::Create, h5::kChecksummedFixed);

    g.set_attribute("time_s", s.time);
    g.set_attribute("stage", s.test.stage);
    g.set_attribute("axial_strain", s.test.axial_strain);
    g.set_attribute("volumetric_strain", s.test.volumetric_strain);
    g.set_attribute("sigma1_pa", s.test.sigma1);
    g.set_attribute("sigma3_pa", s.test.sigma3);
    g.set_attribute("deviator_pa", s.test.deviator);
    g.set_attribute("kinetic_energy_j", s.observables.kinetic_energy);
    g.set_attribute("unbalanced_ratio", s.observables.unbalanced_ratio);
    g.set_attribute("coordination", s.observables.coordination);
    g.set_attribute("contacts", s.observables.contacts);
    g.set_attribute("sliding", s.observables.sliding);
    g.set_attribute("rolling_plastic", s.observables.rolling_plastic);
    g.set_attribute("particles", static_cast<int64_t>(n));
    // Written last: a reader counts a snapshot only once "step" is there (complete).
    g.set_attribute("step", s.step);
    results::put_digest(g);
    impl_->file->flush();
  });
  ++impl_->snapshots;
}

void ResultsWriter::write_fabric(const std::string& when, const Fabric& f) {
  results::check_fabric_name(impl_->path, when);
  const std::string name = "/fabric/" + when;
  guard(impl_->path, "writing " + name, [&] {
    h5::Group g = impl_->file->create_group(name, Mode::Overwrite);  // rewritten, not appended
    for (const auto& [hname, h] :
         {std::pair<const char*, const Histogram*>{"elevation", &f.elevation},
          {"azimuth", &f.azimuth},
          {"radius", &f.radius},
          {"normal_force", &f.normal_force}}) {
      h5::Dataset d = h5::write(g, hname, std::span<const double>(h->counts), Mode::Create);
      d.set_attribute("lo", h->lo);
      d.set_attribute("hi", h->hi);
      d.set_attribute("quantity", h->quantity);
    }
    results::put_digest(g);
    impl_->file->flush();
  });
}

void ResultsWriter::write_summary(const TestSummary& s) {
  guard(impl_->path, "writing /summary", [&] {
    h5::Group g = impl_->file->create_group("/summary", Mode::Overwrite);
    results::write_summary(g, s);
    results::put_digest(g);
    impl_->file->flush();
  });
}

}  // namespace triax
