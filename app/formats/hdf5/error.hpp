// The HDF5 layer's errors: every failed HDF5 call becomes one of these, its message starting
// with the path of the object concerned ("/snapshots/000000/positions: ...") and ending with
// libhdf5's innermost reason when it gave one. Callers add the file name.
#pragma once
#include <stdexcept>
#include <string>

namespace triax::h5 {

class Error : public std::runtime_error {
 public:
  Error(std::string object, std::string detail)
      : std::runtime_error(object + ": " + detail),
        object_(std::move(object)),
        detail_(std::move(detail)) {}
  const std::string& object() const { return object_; }  // the path inside the file
  const std::string& detail() const { return detail_; }  // what() after "object: "

 private:
  std::string object_, detail_;
};

// The file, group, dataset or attribute does not exist (or a damaged link table hides it).
class NotFound : public Error {
 public:
  using Error::Error;
};

// Mode::Create found the name already taken.
class AlreadyExists : public Error {
 public:
  using Error::Error;
};

// The object exists but its rank, extent or element type is not what the reader asked for.
class ShapeError : public Error {
 public:
  using Error::Error;
};

// A checksum failed, or the file claims storage its data cannot need: the file is damaged.
class Damaged : public Error {
 public:
  using Error::Error;
};

}  // namespace triax::h5
