// Datasets of the HDF5 layer: creating them (create or overwrite), reading them whole with
// the integrity checks, appending rows to extendible ones.
#include <vector>

#include "app/formats/hdf5/c_api.hpp"
#include "app/formats/hdf5/integrity.hpp"

namespace triax::h5 {

using detail::check;
using detail::fail;
using K = Handle::Kind;

namespace detail {

void read_dataset(hid_t d, hid_t mem, void* out, const std::string& object) {
  if (H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) >= 0) return;
  const std::string stack = error_stack();
  if (stack.find("Fletcher") != std::string::npos)
    throw Damaged(object, "damaged (Fletcher-32 checksum mismatch)");
  if (checksum_failed(stack)) throw Damaged(object, "damaged (" + innermost(stack) + ")");
  throw Error(object, "cannot be read (" + innermost(stack) + ")");
}

}  // namespace detail

std::vector<uint64_t> Dataset::shape() const {
  Handle s = check(H5Dget_space(id()), K::Space, path_, "no dataspace");
  const int rank = H5Sget_simple_extent_ndims(s.id());
  if (rank < 0 || rank > 32) fail<Damaged>(path_, "implausible rank");
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(s.id(), dims.data(), nullptr), path_, "extent");
  return {dims.begin(), dims.end()};
}

uint64_t Dataset::points() const {
  Handle s = check(H5Dget_space(id()), K::Space, path_, "no dataspace");
  const hssize_t n = H5Sget_simple_extent_npoints(s.id());
  if (n < 0) fail<Damaged>(path_, "implausible extent");
  return static_cast<uint64_t>(n);
}

uint64_t Dataset::element_bytes() const {
  Handle t = check(H5Dget_type(id()), K::Datatype, path_, "no type");
  return H5Tget_size(t.id());
}

std::optional<Elem> Dataset::elem() const {
  Handle t = check(H5Dget_type(id()), K::Datatype, path_, "no type");
  for (Elem e : {Elem::F64, Elem::I64, Elem::I32, Elem::U64, Elem::U32, Elem::U8})
    if (H5Tequal(t.id(), detail::file_type(e)) > 0) return e;
  return std::nullopt;
}

void Dataset::check_storage() const {
  const double bytes = static_cast<double>(points()) * static_cast<double>(element_bytes());
  if (bytes >= 64e9) throw Damaged(path_, "damaged (implausible shape or type)");
  if (const std::string why = detail::implausible_storage(id(), bytes); !why.empty())
    throw Damaged(path_, "damaged (" + why + ")");
}

void Dataset::read(void* out, const Type& t) const {
  if (points() == 0) return;
  check_storage();
  detail::Types types = detail::types_of(t, path_);
  detail::read_dataset(id(), types.mem, out, path_);
}

std::vector<unsigned char> Dataset::read_raw() const {
  const uint64_t n = points(), size = element_bytes();
  if (size == 0) throw Damaged(path_, "damaged (implausible shape or type)");
  if (n == 0) return {};
  check_storage();
  Handle t = check(H5Dget_type(id()), K::Datatype, path_, "no type");
  std::vector<unsigned char> buf(n * size);
  detail::read_dataset(id(), t.id(), buf.data(), path_);
  return buf;
}

void Dataset::write(const void* data, const Type& t) {
  if (points() == 0) return;  // nothing to write (the buffer may be null)
  detail::Types types = detail::types_of(t, path_);
  check(H5Dwrite(id(), types.mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path_, "cannot write");
}

namespace {
// Writes `rows` rows of `mem` after row `start` of `d`, whose new extent is `dims`.
void write_rows_at(const Dataset& d, const std::vector<uint64_t>& dims, uint64_t start,
                   uint64_t rows, hid_t mem, const void* data) {
  const std::vector<hsize_t> extent(dims.begin(), dims.end());
  check(H5Dset_extent(d.id(), extent.data()), d.path(), "cannot grow (not extendible?)");
  if (rows == 0) return;
  Handle file_space = check(H5Dget_space(d.id()), K::Space, d.path(), "no dataspace");
  std::vector<hsize_t> offset(dims.size(), 0), count(extent);
  offset[0] = start;
  count[0] = rows;
  check(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, offset.data(), nullptr, count.data(),
                            nullptr),
        d.path(), "cannot select the new rows");
  Handle mem_space = check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                           K::Space, d.path(), "dataspace");
  check(H5Dwrite(d.id(), mem, mem_space.id(), file_space.id(), H5P_DEFAULT, data), d.path(),
        "cannot append");
}
}  // namespace

void Dataset::append(const void* data, uint64_t rows, const Type& t) {
  std::vector<uint64_t> dims = shape();
  if (dims.empty()) throw ShapeError(path_, "a scalar cannot grow");
  const uint64_t start = dims[0];
  dims[0] += rows;
  detail::Types types = detail::types_of(t, path_);
  write_rows_at(*this, dims, start, rows, types.mem, data);
}

Appender::Appender(Dataset d, const Type& t) : d_(std::move(d)), shape_(d_.shape()) {
  if (shape_.empty()) throw ShapeError(d_.path(), "a scalar cannot grow");
  rows_ = shape_[0];
  detail::Types types = detail::types_of(t, d_.path());
  mem_owned_ = std::move(types.mem_owned.valid() ? types.mem_owned : types.file_owned);
  mem_ = types.mem;
}

void Appender::append(const void* rows, uint64_t n) {
  std::vector<uint64_t> dims = shape_;
  dims[0] = rows_ + n;
  write_rows_at(d_, dims, rows_, n, mem_, rows);
  rows_ += n;
}

Dataset Node::dataset(const std::string& name) const {
  const std::string p = child_path(name);
  // A link table damaged on disk can hide a dataset: that, too, names it.
  if (!has(name)) throw NotFound(p, "missing");
  return Dataset(
      check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), K::Dataset, p, "cannot be opened"), p);
}

Dataset Node::create_dataset(const std::string& name, const Type& t,
                             const std::vector<uint64_t>& shape, const Storage& s, Mode mode) {
  const std::string p = child_path(name);
  if (shape.empty() || shape.size() > 8) throw ShapeError(p, "a dataset has 1 to 8 dimensions");
  if (has(name)) {
    if (mode == Mode::Create) throw AlreadyExists(p, "exists");
    remove(name);
  }
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  std::vector<hsize_t> maxdims(dims);
  if (s.extendible) maxdims[0] = H5S_UNLIMITED;
  Handle space = check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()),
                       K::Space, p, "dataspace");
  detail::Types types = detail::types_of(t, p);
  size_t row_bytes = H5Tget_size(types.file);
  for (size_t d = 1; d < dims.size(); ++d) row_bytes *= dims[d];
  Handle dcpl = detail::dataset_creation(s, static_cast<int>(dims.size()), dims.data(), row_bytes);
  Handle lcpl = check(H5Pcreate(H5P_LINK_CREATE), K::Plist, p, "link properties");
  check(H5Pset_create_intermediate_group(lcpl.id(), 1), p, "link properties");
  return Dataset(check(H5Dcreate2(id(), name.c_str(), types.file, space.id(), lcpl.id(), dcpl.id(),
                                  H5P_DEFAULT),
                       K::Dataset, p, "cannot be created"),
                 p);
}

}  // namespace triax::h5
