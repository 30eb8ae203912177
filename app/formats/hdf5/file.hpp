// HDF5 objects as RAII values: File, Group (a Node: holds groups and datasets), Dataset,
// each with attributes. Every call that fails throws an h5::Error subtype whose message
// starts with the object's path. Only the layer's sources include hdf5.h.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/formats/hdf5/error.hpp"
#include "app/formats/hdf5/types.hpp"

namespace triax::h5 {

using Id = int64_t;  // hid_t (the layer's sources check that they agree)

// Owns one HDF5 identifier and closes it with the call of its kind.
class Handle {
 public:
  enum class Kind { None, File, Group, Dataset, Space, Datatype, Plist, Attribute };
  Handle() = default;
  Handle(Id id, Kind kind) : id_(id), kind_(kind) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), kind_(o.kind_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Id id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() noexcept;          // closes; a failure is ignored (destructors)
  bool close_checked() noexcept;  // closes; false if HDF5 reported a failure

 private:
  Id id_ = -1;
  Kind kind_ = Kind::None;
};

// Something that carries attributes: a file's root, a group or a dataset.
class Object {
 public:
  const std::string& path() const { return path_; }       // inside the file ("/curve")
  std::string child_path(const std::string& name) const;  // of a member: "/curve/name"
  Id id() const { return h_.id(); }

  bool has_attribute(const std::string& name) const;
  std::vector<std::string> attribute_names() const;  // by name
  void remove_attribute(const std::string& name);    // NotFound if absent
  void set_attribute(const std::string& name, double v, Mode mode = Mode::Create);
  void set_attribute(const std::string& name, int64_t v, Mode mode = Mode::Create);
  void set_attribute(const std::string& name, bool v, Mode mode = Mode::Create);  // u8 0/1
  void set_attribute(const std::string& name, std::span<const double> v,
                     Mode mode = Mode::Create);  // f64[n]
  void set_attribute(const std::string& name, const std::string& v, Mode mode = Mode::Create,
                     Text text = Text::Exact);

  enum class Class { Float, Integer, String, Other };
  Class attribute_class(const std::string& name) const;
  int64_t attribute_count(const std::string& name) const;  // elements (1 for a scalar)
  // Read converted to the asked type (any numeric attribute); NotFound if absent,
  // ShapeError if it is not numeric, or not one value where one is asked for.
  double attribute_double(const std::string& name) const;
  int64_t attribute_int(const std::string& name) const;
  std::vector<double> attribute_doubles(const std::string& name) const;
  std::vector<int64_t> attribute_ints(const std::string& name) const;
  std::string attribute_text(const std::string& name) const;  // fixed or variable length

 protected:
  Object() = default;
  Object(Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
  Handle h_;
  std::string path_;
};

class Group;

class Dataset : public Object {
 public:
  std::vector<uint64_t> shape() const;  // extent per dimension; empty for a scalar
  uint64_t points() const;              // elements in all
  uint64_t element_bytes() const;       // of the type in the file
  std::optional<Elem> elem() const;     // which Elem the file type is (nullopt: another)
  bool holds(Elem e) const { return elem() == e; }

  // The whole dataset converted to `t` (`out` holds points() of them). A failed read
  // throws Damaged when a checksum failed, Error otherwise; storage the data cannot need
  // is refused first (check_storage).
  void read(void* out, const Type& t) const;
  // The whole dataset in its own file type (what verification reads).
  std::vector<unsigned char> read_raw() const;
  void write(const void* data, const Type& t);  // the whole dataset
  // Grows the first dimension by `rows` and writes them at the end (an extendible dataset).
  void append(const void* data, uint64_t rows, const Type& t);
  // Throws Damaged if the file claims more storage for this dataset than its data can
  // need: libhdf5 1.10 allocates what a damaged chunk index claims (4 GB, found by
  // fuzz_results) before it tests any checksum, so call it before reading untrusted data.
  void check_storage() const;

 private:
  friend class Node;
  using Object::Object;
};

// Appends rows to an extendible dataset (a curve written as the run goes), the memory type
// built once rather than per row.
class Appender {
 public:
  Appender(Dataset d, const Type& t);
  void append(const void* rows, uint64_t n);
  uint64_t rows() const { return rows_; }  // along the first dimension
  const Dataset& dataset() const { return d_; }

 private:
  Dataset d_;
  Handle mem_owned_;  // a compound or text memory type; numbers use a predefined one
  Id mem_ = -1;
  std::vector<uint64_t> shape_;
  uint64_t rows_ = 0;
};

// A file's root or a group: holds groups and datasets by name (relative to it, or an
// absolute path).
class Node : public Object {
 public:
  // True if every component of `name` exists (a missing group in the middle is no error).
  bool has(const std::string& name) const;
  Group group(const std::string& name) const;  // NotFound if absent
  Group create_group(const std::string& name, Mode mode = Mode::Create);
  Dataset dataset(const std::string& name) const;  // NotFound if absent, Error if unreadable
  // A new dataset of `shape` (rows first); intermediate groups are created.
  Dataset create_dataset(const std::string& name, const Type& t, const std::vector<uint64_t>& shape,
                         const Storage& s, Mode mode);
  void remove(const std::string& name);  // the link; NotFound if absent

  enum class Kind { Group, Dataset, Other };
  struct Child {
    std::string name;
    Kind kind;
  };
  // The direct members, by name. Throws Damaged naming the member whose header cannot be
  // read, or this node if its link table cannot.
  std::vector<Child> children() const;
  // Every dataset below this node, at any depth, as paths relative to it ("state/world/x").
  std::vector<std::string> datasets_below() const;

 protected:
  using Object::Object;
};

class Group : public Node {
 private:
  friend class Node;
  using Node::Node;
};

class File : public Node {
 public:
  // Creates (truncates) `path`. strong_close: closing the file closes every object still
  // open in it (what a file written whole and fsynced wants).
  static File create(const std::string& path, Format f = Format::Default,
                     bool strong_close = false);
  static File open(const std::string& path, Format f = Format::Default);  // read-only
  // Read-write, for changing a few values in place (the tests' header tool).
  static File open_for_update(const std::string& path, Format f = Format::Default);
  static bool is_hdf5(const std::string& path);  // false for a missing or foreign file

  const std::string& filename() const { return filename_; }
  void flush();  // everything written so far reaches the file (H5Fflush, global)
  void close();  // throws Error if the last writes fail; the destructor closes quietly

 private:
  File(Handle h, std::string filename);
  std::string filename_;
};

}  // namespace triax::h5
