// results.h5 reader (layout in README-results.md): every accessor checks what it reads
// (shapes, checksums, attribute digests) and reports failures as ResultsError naming the
// file and the object.
#include <filesystem>
#include <optional>

#include "app/formats/config_file.hpp"
#include "app/formats/hdf5/easy.hpp"
#include "app/formats/results_checksums.hpp"
#include "app/formats/results_error.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/results_tables.hpp"

namespace triax {

using results::attribute_or;
using results::guard;

struct ResultsReader::Impl {
  std::string path;
  std::optional<h5::File> file;
};

ResultsReader::ResultsReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ResultsError(path + ": no such file");
  if (!h5::File::is_hdf5(path)) throw ResultsError(path + ": not an HDF5 file");
  guard(path, "cannot open", [&] { impl_->file.emplace(h5::File::open(path)); });
}

ResultsReader::~ResultsReader() = default;

std::string ResultsReader::config_toml() const {
  return guard(impl_->path, "reading /config", [&] {
    const h5::Group g = impl_->file->group("/config");
    results::check_digest(g);
    if (!g.has("toml_text")) return results::text_attribute_or_empty(g, "toml");  // older files
    return h5::read_text(g, "toml_text");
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
    if (impl_->file->dataset("/curve").shape().size() != 1)
      throw ResultsError(impl_->path + ": /curve is not a 1-D table");
    return h5::read_rows<CurvePoint>(*impl_->file, "/curve", results::curve_row());
  });
}

std::optional<TestSummary> ResultsReader::summary() const {
  return guard(impl_->path, "reading /summary", [&]() -> std::optional<TestSummary> {
    if (!impl_->file->has("/summary")) return std::nullopt;
    const h5::Group g = impl_->file->group("/summary");
    results::check_digest(g);
    return results::read_summary(g);
  });
}

size_t ResultsReader::snapshot_count() const {
  return guard(impl_->path, "reading /snapshots", [&] {
    size_t k = 0;
    // Count complete snapshots in order; a run killed mid-snapshot leaves one without "step".
    while (impl_->file->has(results::snapshot_name(k)) &&
           impl_->file->group(results::snapshot_name(k)).has_attribute("step"))
      ++k;
    return k;
  });
}

namespace {

std::vector<Vec3> vec3s(const h5::Node& g, const char* name, uint64_t* rows) {
  const std::vector<double> v = h5::read<double>(g, name, 3, rows);
  std::vector<Vec3> out(*rows);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

}  // namespace

Snapshot ResultsReader::snapshot(size_t k) const {
  const size_t count = snapshot_count();
  if (k >= count)
    throw ResultsError(impl_->path + ": snapshot " + std::to_string(k) + " out of range (" +
                       std::to_string(count) + " stored)");
  const std::string name = results::snapshot_name(k);
  return guard(impl_->path, "reading " + name, [&] {
    const h5::Group g = impl_->file->group(name);
    results::check_digest(g);
    Snapshot s;
    s.radii = h5::read<double>(g, "radii");
    const uint64_t n = s.radii.size();
    uint64_t rows = 0;
    auto expect = [&](uint64_t got, uint64_t want, const std::string& what) {
      if (got != want)
        throw ResultsError(impl_->path + ": " + name + "/" + what + " does not match radii (" +
                           std::to_string(n) + " particles)");
    };
    s.positions = vec3s(g, "positions", &rows);
    expect(rows, n, "positions");
    const std::vector<double> q = h5::read<double>(g, "orientations", 4, &rows);
    expect(rows, n, "orientations");
    s.orientations.resize(n);
    for (size_t i = 0; i < n; ++i)
      s.orientations[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    s.velocities = vec3s(g, "velocities", &rows);
    expect(rows, n, "velocities");
    s.angular_velocities = vec3s(g, "angular_velocities", &rows);
    expect(rows, n, "angular_velocities");

    const h5::Group c = g.group("contacts");
    const std::vector<uint32_t> a = h5::read<uint32_t>(c, "a");
    const uint64_t nc = a.size();
    auto scalars = [&](const char* dname) {
      std::vector<double> v = h5::read<double>(c, dname);
      expect(v.size(), nc, std::string("contacts/") + dname);
      return v;
    };
    const std::vector<uint32_t> b = h5::read<uint32_t>(c, "b");
    expect(b.size(), nc, "contacts/b");
    const std::vector<Vec3> normal = vec3s(c, "normal", &rows);
    expect(rows, nc, "contacts/normal");
    const std::vector<double> fn = scalars("fn");
    const std::vector<Vec3> ft = vec3s(c, "ft", &rows);
    expect(rows, nc, "contacts/ft");
    const std::vector<Vec3> moment = vec3s(c, "moment", &rows);
    expect(rows, nc, "contacts/moment");
    const std::vector<double> ratio = scalars("rolling_ratio");
    const std::vector<uint8_t> sliding = h5::read<uint8_t>(c, "sliding");
    expect(sliding.size(), nc, "contacts/sliding");
    s.contacts.resize(nc);
    for (size_t i = 0; i < nc; ++i)
      s.contacts[i] = {a[i], b[i], normal[i], fn[i], ft[i], moment[i], ratio[i], sliding[i] != 0};

    const std::vector<results::WallRow> walls =
        h5::read_rows<results::WallRow>(g, "walls", results::wall_row());
    if (walls.size() != 6)
      throw ResultsError(impl_->path + ": " + name + "/walls must have 6 rows");
    for (int w = 0; w < 6; ++w)
      s.walls[w] = {walls[w].axis, walls[w].side, walls[w].position_m, walls[w].force_n,
                    walls[w].stress_pa};

    s.step = attribute_or(g, "step", int64_t{0});
    s.time = attribute_or(g, "time_s", 0.0);
    s.test.stage = results::text_attribute_or_empty(g, "stage");
    s.test.axial_strain = attribute_or(g, "axial_strain", 0.0);
    s.test.volumetric_strain = attribute_or(g, "volumetric_strain", 0.0);
    s.test.sigma1 = attribute_or(g, "sigma1_pa", 0.0);
    s.test.sigma3 = attribute_or(g, "sigma3_pa", 0.0);
    s.test.deviator = attribute_or(g, "deviator_pa", 0.0);
    s.observables.kinetic_energy = attribute_or(g, "kinetic_energy_j", 0.0);
    s.observables.unbalanced_ratio = attribute_or(g, "unbalanced_ratio", 0.0);
    s.observables.coordination = attribute_or(g, "coordination", 0.0);
    s.observables.contacts = attribute_or(g, "contacts", int64_t{0});
    s.observables.sliding = attribute_or(g, "sliding", int64_t{0});
    s.observables.rolling_plastic = attribute_or(g, "rolling_plastic", int64_t{0});
    return s;
  });
}

std::optional<Fabric> ResultsReader::fabric(const std::string& when) const {
  results::check_fabric_name(impl_->path, when);
  const std::string name = "/fabric/" + when;
  return guard(impl_->path, "reading " + name, [&]() -> std::optional<Fabric> {
    if (!impl_->file->has(name)) return std::nullopt;
    const h5::Group g = impl_->file->group(name);
    results::check_digest(g);
    Fabric f;
    auto histogram = [&](const char* hname) {
      Histogram h;
      h.counts = h5::read<double>(g, hname);
      const h5::Dataset d = g.dataset(hname);
      h.lo = attribute_or(d, "lo", 0.0);
      h.hi = attribute_or(d, "hi", 0.0);
      h.quantity = results::text_attribute_or_empty(d, "quantity");
      return h;
    };
    f.elevation = histogram("elevation");
    f.azimuth = histogram("azimuth");
    f.radius = histogram("radius");
    f.normal_force = histogram("normal_force");
    return f;
  });
}

namespace {

// Walks `g` (its links by name), reading every dataset whole (its storage checked first);
// the first damaged object is named.
void verify_node(const h5::Node& g) {
  for (const h5::Node::Child& c : g.children()) {
    try {
      if (c.kind == h5::Node::Kind::Group)
        verify_node(g.group(c.name));
      else if (c.kind == h5::Node::Kind::Dataset)
        (void)g.dataset(c.name).read_raw();
    } catch (const h5::Damaged&) {
      throw;
    } catch (const h5::Error& e) {
      throw h5::Damaged(e.object(), "damaged (" + e.detail() + ")");
    }
  }
}

}  // namespace

void ResultsReader::verify() const {
  guard(impl_->path, "checking", [&] {
    const h5::File& f = *impl_->file;
    verify_node(f);
    // Attribute digests, group by group (the walk above has read every dataset).
    std::vector<std::string> groups{"/config", "/summary"};
    if (f.has("/fabric"))
      for (const h5::Node::Child& c : f.group("/fabric").children())
        groups.push_back("/fabric/" + c.name);
    for (size_t k = 0; f.has(results::snapshot_name(k)); ++k)
      groups.push_back(results::snapshot_name(k));
    for (const std::string& g : groups)
      if (f.has(g)) results::check_digest(f.group(g));
  });
  // The walk sees only what the link tables list: a damaged one can hide a dataset that
  // the readers below expect. Run them too, so that whatever verify() passes can be read.
  (void)config();
  (void)curve();
  (void)summary();
  for (const char* when : {"isotropic", "final"}) (void)fabric(when);
  for (size_t k = 0; k < snapshot_count(); ++k) (void)snapshot(k);
}

}  // namespace triax
