// Handles, errors, types, attributes, groups and files of the HDF5 layer.
#include <algorithm>
#include <cstring>

#include "app/formats/hdf5/c_api.hpp"
#include "app/formats/hdf5/integrity.hpp"

namespace triax::h5 {

// ---------- handles ----------

namespace {
herr_t close_id(Id id, Handle::Kind kind) {
  switch (kind) {
    case Handle::Kind::File:
      return H5Fclose(id);
    case Handle::Kind::Group:
      return H5Gclose(id);
    case Handle::Kind::Dataset:
      return H5Dclose(id);
    case Handle::Kind::Space:
      return H5Sclose(id);
    case Handle::Kind::Datatype:
      return H5Tclose(id);
    case Handle::Kind::Plist:
      return H5Pclose(id);
    case Handle::Kind::Attribute:
      return H5Aclose(id);
    case Handle::Kind::None:
      break;
  }
  return 0;
}
}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    kind_ = o.kind_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() noexcept {
  if (id_ >= 0) close_id(id_, kind_);
  id_ = -1;
}

bool Handle::close_checked() noexcept {
  const herr_t rc = id_ >= 0 ? close_id(id_, kind_) : 0;
  id_ = -1;
  return rc >= 0;
}

size_t elem_bytes(Elem e) {
  switch (e) {
    case Elem::F64:
    case Elem::I64:
    case Elem::U64:
      return 8;
    case Elem::I32:
    case Elem::U32:
      return 4;
    case Elem::U8:
      return 1;
  }
  return 1;
}

// ---------- errors and types ----------

namespace detail {

void quiet() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

namespace {
herr_t collect(unsigned, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<std::string*>(data);
  if (e->desc && *e->desc) {
    if (!out->empty()) *out += "; ";
    *out += e->desc;
  }
  return 0;
}
}  // namespace

std::string error_stack() {
  std::string out;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &out);
  return out;
}

std::string innermost(const std::string& stack) {
  return stack.substr(0, stack.find("; "));
}

bool checksum_failed(const std::string& stack) {
  return stack.find("checksum") != std::string::npos ||
         stack.find("Fletcher32") != std::string::npos;
}

hid_t file_type(Elem e) {
  switch (e) {
    case Elem::F64:
      return H5T_IEEE_F64LE;
    case Elem::I64:
      return H5T_STD_I64LE;
    case Elem::I32:
      return H5T_STD_I32LE;
    case Elem::U64:
      return H5T_STD_U64LE;
    case Elem::U32:
      return H5T_STD_U32LE;
    case Elem::U8:
      return H5T_STD_U8LE;
  }
  return H5T_STD_U8LE;
}

hid_t mem_type(Elem e) {
  switch (e) {
    case Elem::F64:
      return H5T_NATIVE_DOUBLE;
    case Elem::I64:
      return H5T_NATIVE_INT64;
    case Elem::I32:
      return H5T_NATIVE_INT32;
    case Elem::U64:
      return H5T_NATIVE_UINT64;
    case Elem::U32:
      return H5T_NATIVE_UINT32;
    case Elem::U8:
      return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_UINT8;
}

Types types_of(const Type& t, const std::string& object) {
  Types out;
  switch (t.kind) {
    case Type::Kind::Number:
      out.file = file_type(t.elem);
      out.mem = mem_type(t.elem);
      break;
    case Type::Kind::VarText: {
      out.file_owned = check(H5Tcopy(H5T_C_S1), Handle::Kind::Datatype, object, "text type");
      check(H5Tset_size(out.file_owned.id(), H5T_VARIABLE), object, "text type");
      out.file = out.mem = out.file_owned.id();
      break;
    }
    case Type::Kind::Row: {
      size_t packed = 0;
      for (const Member& m : t.row->members) packed += elem_bytes(m.type);
      out.file_owned =
          check(H5Tcreate(H5T_COMPOUND, packed), Handle::Kind::Datatype, object, "row type");
      out.mem_owned =
          check(H5Tcreate(H5T_COMPOUND, t.row->size), Handle::Kind::Datatype, object, "row type");
      size_t off = 0;
      for (const Member& m : t.row->members) {
        check(H5Tinsert(out.file_owned.id(), m.name.c_str(), off, file_type(m.type)), object,
              "row member " + m.name);
        check(H5Tinsert(out.mem_owned.id(), m.name.c_str(), m.offset, mem_type(m.type)), object,
              "row member " + m.name);
        off += elem_bytes(m.type);
      }
      out.file = out.file_owned.id();
      out.mem = out.mem_owned.id();
      break;
    }
  }
  return out;
}

void reclaim_strings(hid_t type, hid_t space, void* buf) {
#if H5_VERSION_GE(1, 12, 0)
  H5Treclaim(type, space, H5P_DEFAULT, buf);
#else
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, buf);
#endif
}

}  // namespace detail

using detail::check;
using detail::fail;
using K = Handle::Kind;

// ---------- attributes ----------

std::string Object::child_path(const std::string& name) const {
  if (!name.empty() && name.front() == '/') return name;
  return (path_ == "/" ? "/" : path_ + "/") + name;
}

bool Object::has_attribute(const std::string& name) const {
  const htri_t e = H5Aexists(id(), name.c_str());
  if (e < 0) fail(path_, "cannot look up attribute " + name);
  return e > 0;
}

std::vector<std::string> Object::attribute_names() const {  // by name
  detail::ObjectInfo info;
  check(detail::object_info(id(), &info, H5O_INFO_NUM_ATTRS), path_, "cannot list its attributes");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    const ssize_t len =
        H5Aget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail(path_, "cannot list its attributes");
    std::string s(static_cast<size_t>(len) + 1, '\0');
    H5Aget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, s.data(), s.size(), H5P_DEFAULT);
    s.resize(static_cast<size_t>(len));
    names.push_back(std::move(s));
  }
  return names;
}

void Object::remove_attribute(const std::string& name) {
  if (!has_attribute(name)) throw NotFound(path_, "no attribute " + name);
  check(H5Adelete(id(), name.c_str()), path_, "cannot remove attribute " + name);
}

namespace {

Handle open_attribute(const Object& o, const std::string& name) {
  const htri_t e = H5Aexists(o.id(), name.c_str());
  if (e == 0) throw NotFound(o.path(), "no attribute " + name);
  return check(H5Aopen(o.id(), name.c_str(), H5P_DEFAULT), K::Attribute, o.path(),
               "cannot open attribute " + name);
}

// Creates attribute `name` (replacing it with Mode::Overwrite) and writes `data` as `mem`.
void put_attribute(Object& o, const std::string& name, hid_t file_t, hid_t space, hid_t mem,
                   const void* data, Mode mode) {
  if (o.has_attribute(name)) {
    if (mode == Mode::Create) throw AlreadyExists(o.path(), "attribute " + name + " exists");
    o.remove_attribute(name);
  }
  Handle a = check(H5Acreate2(o.id(), name.c_str(), file_t, space, H5P_DEFAULT, H5P_DEFAULT),
                   K::Attribute, o.path(), "cannot create attribute " + name);
  check(H5Awrite(a.id(), mem, data), o.path(), "cannot write attribute " + name);
}

Handle scalar_space(const std::string& object) {
  return check(H5Screate(H5S_SCALAR), K::Space, object, "dataspace");
}

}  // namespace

void Object::set_attribute(const std::string& name, double v, Mode mode) {
  put_attribute(*this, name, H5T_IEEE_F64LE, scalar_space(path_).id(), H5T_NATIVE_DOUBLE, &v, mode);
}

void Object::set_attribute(const std::string& name, int64_t v, Mode mode) {
  put_attribute(*this, name, H5T_STD_I64LE, scalar_space(path_).id(), H5T_NATIVE_INT64, &v, mode);
}

void Object::set_attribute(const std::string& name, bool v, Mode mode) {
  const uint8_t b = v ? 1 : 0;
  put_attribute(*this, name, H5T_STD_U8LE, scalar_space(path_).id(), H5T_NATIVE_UINT8, &b, mode);
}

void Object::set_attribute(const std::string& name, std::span<const double> v, Mode mode) {
  const hsize_t n = v.size();
  Handle space = check(H5Screate_simple(1, &n, nullptr), K::Space, path_, "dataspace");
  put_attribute(*this, name, H5T_IEEE_F64LE, space.id(), H5T_NATIVE_DOUBLE, v.data(), mode);
}

void Object::set_attribute(const std::string& name, const std::string& v, Mode mode, Text text) {
  Handle t = check(H5Tcopy(H5T_C_S1), K::Datatype, path_, "text type");
  const char* p = v.c_str();
  const void* data = p;
  switch (text) {
    case Text::Exact:
      check(H5Tset_size(t.id(), std::max<size_t>(v.size(), 1)), path_, "text type");
      check(H5Tset_cset(t.id(), H5T_CSET_UTF8), path_, "text type");
      check(H5Tset_strpad(t.id(), H5T_STR_NULLPAD), path_, "text type");
      break;
    case Text::CString:
      check(H5Tset_size(t.id(), v.size() + 1), path_, "text type");
      break;
    case Text::Variable:
      check(H5Tset_size(t.id(), H5T_VARIABLE), path_, "text type");
      data = &p;
      break;
  }
  put_attribute(*this, name, t.id(), scalar_space(path_).id(), t.id(), data, mode);
}

Object::Class Object::attribute_class(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  Handle t = check(H5Aget_type(a.id()), K::Datatype, path_, "attribute " + name);
  switch (H5Tget_class(t.id())) {
    case H5T_FLOAT:
      return Class::Float;
    case H5T_INTEGER:
      return Class::Integer;
    case H5T_STRING:
      return Class::String;
    default:
      return Class::Other;
  }
}

int64_t Object::attribute_count(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  Handle s = check(H5Aget_space(a.id()), K::Space, path_, "attribute " + name);
  const hssize_t n = H5Sget_simple_extent_npoints(s.id());
  if (n < 0) fail(path_, "attribute " + name + ": no extent");
  return n;
}

namespace {
template <class T>
std::vector<T> read_numbers(const Object& o, const std::string& name, hid_t mem) {
  const Object::Class c = o.attribute_class(name);
  if (c != Object::Class::Float && c != Object::Class::Integer)
    throw ShapeError(o.path(), "attribute " + name + " is not a number");
  std::vector<T> v(static_cast<size_t>(o.attribute_count(name)));
  Handle a = open_attribute(o, name);
  if (!v.empty()) check(H5Aread(a.id(), mem, v.data()), o.path(), "cannot read attribute " + name);
  return v;
}
template <class T>
T one(const Object& o, const std::string& name, std::vector<T> v) {
  if (v.size() != 1) throw ShapeError(o.path(), "attribute " + name + " is not one value");
  return v[0];
}
}  // namespace

std::vector<double> Object::attribute_doubles(const std::string& name) const {
  return read_numbers<double>(*this, name, H5T_NATIVE_DOUBLE);
}
std::vector<int64_t> Object::attribute_ints(const std::string& name) const {
  return read_numbers<int64_t>(*this, name, H5T_NATIVE_INT64);
}
double Object::attribute_double(const std::string& name) const {
  return one(*this, name, attribute_doubles(name));
}
int64_t Object::attribute_int(const std::string& name) const {
  return one(*this, name, attribute_ints(name));
}

std::string Object::attribute_text(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  Handle t = check(H5Aget_type(a.id()), K::Datatype, path_, "attribute " + name);
  if (H5Tget_class(t.id()) != H5T_STRING)
    throw ShapeError(path_, "attribute " + name + " is not text");
  if (attribute_count(name) != 1) throw ShapeError(path_, "attribute " + name + " is not one text");
  const htri_t variable = H5Tis_variable_str(t.id());
  if (variable < 0) fail(path_, "attribute " + name);
  if (variable > 0) {
    char* p = nullptr;
    check(H5Aread(a.id(), t.id(), &p), path_, "cannot read attribute " + name);
    std::string v = p ? p : "";
    H5free_memory(p);
    return v;
  }
  const size_t size = H5Tget_size(t.id());
  std::string buf(size + 1, '\0');
  check(H5Aread(a.id(), t.id(), buf.data()), path_, "cannot read attribute " + name);
  return std::string(buf.c_str());  // up to the first NUL, padding dropped
}

// ---------- groups ----------

bool Node::has(const std::string& name) const {
  // H5Lexists needs the intermediate groups to exist: one component at a time.
  size_t pos = name.empty() || name.front() != '/' ? 0 : 1;
  while (pos <= name.size()) {
    size_t next = name.find('/', pos);
    if (next == std::string::npos) next = name.size();
    const std::string prefix = name.substr(0, next);
    if (!prefix.empty() && prefix != "/") {
      const htri_t e = H5Lexists(id(), prefix.c_str(), H5P_DEFAULT);
      if (e <= 0) return false;
      detail::ObjectInfo info;
      if (next < name.size() &&
          (detail::object_info_by_name(id(), prefix.c_str(), &info, H5O_INFO_BASIC) < 0 ||
           info.type != H5O_TYPE_GROUP))
        return false;
    }
    pos = next + 1;
  }
  return true;
}

Group Node::group(const std::string& name) const {
  const std::string p = child_path(name);
  if (!has(name)) throw NotFound(p, "no such group");
  return Group(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), K::Group, p, "cannot be opened"),
               p);
}

Group Node::create_group(const std::string& name, Mode mode) {
  const std::string p = child_path(name);
  if (has(name)) {
    if (mode == Mode::Create) throw AlreadyExists(p, "exists");
    remove(name);
  }
  return Group(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     K::Group, p, "cannot be created"),
               p);
}

void Node::remove(const std::string& name) {
  const std::string p = child_path(name);
  if (!has(name)) throw NotFound(p, "no such object");
  check(H5Ldelete(id(), name.c_str(), H5P_DEFAULT), p, "cannot be removed");
}

namespace {
herr_t collect_name(hid_t, const char* name, const detail::LinkInfo*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}
herr_t collect_dataset(hid_t, const char* name, const detail::ObjectInfo* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}
}  // namespace

std::vector<Node::Child> Node::children() const {
  std::vector<std::string> names;
  if (detail::iterate_links(id(), collect_name, &names) < 0)
    fail<Damaged>(path_, "its metadata is damaged");
  std::vector<Child> out;
  for (const std::string& n : names) {
    detail::ObjectInfo info;
    if (detail::object_info_by_name(id(), n.c_str(), &info, H5O_INFO_BASIC) < 0)
      fail<Damaged>(child_path(n), "its metadata is damaged");
    out.push_back({n, info.type == H5O_TYPE_GROUP     ? Kind::Group
                      : info.type == H5O_TYPE_DATASET ? Kind::Dataset
                                                      : Kind::Other});
  }
  return out;
}

std::vector<std::string> Node::datasets_below() const {
  std::vector<std::string> names;
  if (detail::visit_objects(id(), collect_dataset, &names, H5O_INFO_BASIC) < 0)
    fail<Damaged>(path_, "cannot list its datasets (damaged?)");
  return names;
}

// ---------- files ----------

File::File(Handle h, std::string filename)
    : Node(std::move(h), "/"), filename_(std::move(filename)) {}

File File::create(const std::string& path, Format f, bool strong_close) {
  detail::quiet();
  Handle fapl = detail::file_access(f, strong_close);
  return File(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), K::File, path,
                    "cannot create"),
              path);
}

File File::open(const std::string& path, Format f) {
  detail::quiet();
  Handle fapl = detail::file_access(f, false);
  Handle h = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id()), K::File, path, "cannot open");
  return File(std::move(h), path);
}

File File::open_for_update(const std::string& path, Format f) {
  detail::quiet();
  Handle fapl = detail::file_access(f, false);
  Handle h = check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id()), K::File, path, "cannot open");
  return File(std::move(h), path);
}

bool File::is_hdf5(const std::string& path) {
  detail::quiet();
  return H5Fis_hdf5(path.c_str()) > 0;
}

void File::flush() {
  check(H5Fflush(id(), H5F_SCOPE_GLOBAL), filename_, "flush failed");
}

void File::close() {
  if (!h_.close_checked()) fail(filename_, "close failed");
}

}  // namespace triax::h5
