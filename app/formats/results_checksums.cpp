#include "app/formats/results_checksums.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "app/formats/hdf5/easy.hpp"
#include "engine/state_hash.hpp"

namespace triax::results {

namespace {

// A text as its 8-byte length, then its bytes.
void text(Fnv1a& f, const std::string& s) {
  const uint64_t n = s.size();
  f.bytes(&n, 8);
  f.bytes(s.data(), s.size());
}

// Sorted by name; numbers as f64 or i64 (whatever their stored width), up to 63 values.
void digest_attributes(const h5::Object& o, const std::string& prefix, Fnv1a& f) {
  std::vector<std::string> names = o.attribute_names();
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    text(f, prefix + name);
    const h5::Object::Class cls = o.attribute_class(name);
    const int64_t count = o.attribute_count(name);
    if (cls == h5::Object::Class::String) {
      text(f, o.attribute_text(name));
    } else if (cls == h5::Object::Class::Float && count > 0 && count < 64) {
      const std::vector<double> v = o.attribute_doubles(name);
      f.bytes(v.data(), v.size() * 8);
    } else if (cls == h5::Object::Class::Integer && count > 0 && count < 64) {
      const std::vector<int64_t> v = o.attribute_ints(name);
      f.bytes(v.data(), v.size() * 8);
    } else {
      text(f, "?");
    }
  }
}

}  // namespace

uint64_t attributes_digest(const h5::Group& g) {
  Fnv1a f;
  digest_attributes(g, "", f);
  std::vector<std::string> datasets;
  for (const h5::Node::Child& c : g.children())
    if (c.kind == h5::Node::Kind::Dataset && c.name != kDigestName) datasets.push_back(c.name);
  std::sort(datasets.begin(), datasets.end());
  for (const std::string& c : datasets) digest_attributes(g.dataset(c), c + "/", f);
  return f.digest();
}

void put_digest(h5::Group& g) {
  h5::write_value<uint64_t>(g, kDigestName, attributes_digest(g), h5::Mode::Overwrite);
}

void check_digest(const h5::Group& g) {
  if (!g.has(kDigestName)) return;
  const h5::Dataset d = g.dataset(kDigestName);
  if (d.shape() != std::vector<uint64_t>{1}) throw h5::Damaged(d.path(), "not a single digest");
  uint64_t stored = 0;
  d.read(&stored, h5::Elem::U64);
  if (stored != attributes_digest(g))
    throw h5::Damaged(g.path(),
                      "attributes damaged (their digest " + d.path() + " does not match)");
}

}  // namespace triax::results
