// Writing and reading whole datasets in one call (after HighFive's H5Easy): the caller says
// whether the name may already exist (Mode), and every read checks the shape it expects.
//   h5::write(group, "radii", std::span<const double>(r), Mode::Create);
//   std::vector<double> r = h5::read<double>(group, "radii");
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/formats/hdf5/file.hpp"

namespace triax::h5 {

// A 1-d dataset of `v`.
template <class T>
Dataset write(Node& at, const std::string& name, std::span<const T> v, Mode mode,
              const Storage& s = kChecksummed) {
  Dataset d = at.create_dataset(name, elem_of<T>(), {v.size()}, s, mode);
  d.write(v.data(), elem_of<T>());
  return d;
}

// A rows x cols dataset of `v` (row-major, rows = v.size() / cols).
template <class T>
Dataset write(Node& at, const std::string& name, std::span<const T> v, uint64_t cols, Mode mode,
              const Storage& s = kChecksummed) {
  if (cols == 0 || v.size() % cols != 0)
    throw ShapeError(
        at.child_path(name),
        std::to_string(v.size()) + " values are no whole rows of " + std::to_string(cols));
  Dataset d = at.create_dataset(name, elem_of<T>(), {v.size() / cols, cols}, s, mode);
  d.write(v.data(), elem_of<T>());
  return d;
}

// One value, stored as a 1-d dataset of one element (a chunked, checksummed dataset
// cannot be an HDF5 scalar).
template <class T>
Dataset write_value(Node& at, const std::string& name, T v, Mode mode,
                    const Storage& s = kChecksummed) {
  return write(at, name, std::span<const T>(&v, 1), mode, s);
}

// Text as a 1-d dataset of bytes (u8): checksummed like any other data.
inline Dataset write_text(Node& at, const std::string& name, std::string_view text, Mode mode,
                          const Storage& s = kChecksummed) {
  return write(at, name,
               std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
               mode, s);
}

// One variable-length string per element (a text column for other tools).
Dataset write_texts(Node& at, const std::string& name, const std::vector<std::string>& v, Mode mode,
                    const Storage& s = kContiguous);

// `n` rows of a compound `row` type, read from `rows` (an array of the struct).
inline Dataset write_rows(Node& at, const std::string& name, const void* rows, uint64_t n,
                          const RowType& row, Mode mode, const Storage& s = kChecksummed) {
  Dataset d = at.create_dataset(name, row, {n}, s, mode);
  d.write(rows, row);
  return d;
}

// The 1-d dataset `name`; ShapeError if it has another rank.
template <class T>
std::vector<T> read(const Node& at, const std::string& name) {
  const Dataset d = at.dataset(name);
  const std::vector<uint64_t> shape = d.shape();
  if (shape.size() != 1) throw ShapeError(d.path(), "expected a 1-D array");
  std::vector<T> v(shape[0]);
  d.read(v.data(), elem_of<T>());
  return v;
}

// The rows x `cols` dataset `name`, row-major; ShapeError if it has another rank or width.
template <class T>
std::vector<T> read(const Node& at, const std::string& name, uint64_t cols, uint64_t* rows) {
  const Dataset d = at.dataset(name);
  const std::vector<uint64_t> shape = d.shape();
  if (shape.size() != 2 || shape[1] != cols)
    throw ShapeError(d.path(), "expected an N x " + std::to_string(cols) + " array");
  std::vector<T> v(shape[0] * cols);
  d.read(v.data(), elem_of<T>());
  *rows = shape[0];
  return v;
}

// A dataset of exactly one value.
template <class T>
T read_value(const Node& at, const std::string& name) {
  const std::vector<T> v = read<T>(at, name);
  if (v.size() != 1) throw ShapeError(at.dataset(name).path(), "not a single value");
  return v[0];
}

inline std::string read_text(const Node& at, const std::string& name) {
  const std::vector<uint8_t> b = read<uint8_t>(at, name);
  return std::string(b.begin(), b.end());
}

std::vector<std::string> read_texts(const Node& at, const std::string& name);

// The rows of a 1-d compound dataset, as `Row` structs described by `row`.
template <class Row>
std::vector<Row> read_rows(const Node& at, const std::string& name, const RowType& row) {
  const Dataset d = at.dataset(name);
  const std::vector<uint64_t> shape = d.shape();
  if (shape.size() != 1) throw ShapeError(d.path(), "expected a 1-D table");
  std::vector<Row> v(shape[0]);
  d.read(v.data(), row);
  return v;
}

}  // namespace triax::h5
