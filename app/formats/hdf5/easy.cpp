#include "app/formats/hdf5/easy.hpp"

#include "app/formats/hdf5/c_api.hpp"

namespace triax::h5 {

Dataset write_texts(Node& at, const std::string& name, const std::vector<std::string>& v, Mode mode,
                    const Storage& s) {
  Dataset d = at.create_dataset(name, Type::var_text(), {v.size()}, s, mode);
  std::vector<const char*> p;
  for (const std::string& x : v) p.push_back(x.c_str());
  d.write(p.data(), Type::var_text());
  return d;
}

std::vector<std::string> read_texts(const Node& at, const std::string& name) {
  const Dataset d = at.dataset(name);
  const std::vector<uint64_t> shape = d.shape();
  if (shape.size() != 1) throw ShapeError(d.path(), "expected a 1-D array");
  detail::Types t = detail::types_of(Type::var_text(), d.path());
  {
    Handle ft = detail::check(H5Dget_type(d.id()), Handle::Kind::Datatype, d.path(), "no type");
    if (H5Tis_variable_str(ft.id()) <= 0)
      throw ShapeError(d.path(), "expected variable-length text");
  }
  std::vector<char*> p(shape[0], nullptr);
  d.read(p.data(), Type::var_text());
  std::vector<std::string> out;
  for (char* s : p) out.emplace_back(s ? s : "");
  Handle space = detail::check(H5Dget_space(d.id()), Handle::Kind::Space, d.path(), "dataspace");
  if (!p.empty()) detail::reclaim_strings(t.mem, space.id(), p.data());
  return out;
}

}  // namespace triax::h5
