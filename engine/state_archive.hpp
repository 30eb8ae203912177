// The engine's complete dynamic state as named arrays of plain numbers, for checkpoints.
// World and TriaxialTest write every array their next step reads (save_state) and read
// them back (load_state); where they go is the caller's business: MemoryArchive here
// (tests, the studio's saved states), an HDF5 file in app/formats (checkpoint.h5). The
// engine itself does no I/O and knows no file format.
//
// Names are paths ("world/particles/x"); an array has one element type and a count.
// A reader checks both: a missing array or one of another type or length is a
// StateError naming it, never a silent default.
#pragma once
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/state_layout.hpp"
#include "engine/vec.hpp"

namespace triax {

class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ElemType : uint8_t { F64 = 1, I64 = 2, U32 = 3, U8 = 4 };
const char* elem_type_name(ElemType t);

class StateWriter {
 public:
  virtual ~StateWriter() = default;
  virtual void put(const std::string& name, ElemType type, const void* data, size_t count) = 0;
};

class StateReader {
 public:
  virtual ~StateReader() = default;
  // Elements stored under `name`; throws StateError if it is missing or of another type.
  virtual size_t count(const std::string& name, ElemType type) const = 0;
  // Copies exactly `count` elements (the stored count must be that).
  virtual void get(const std::string& name, ElemType type, void* data, size_t count) const = 0;
};

// ---- typed helpers: scalars and vectors of the engine's element types

template <class T>
struct StateElem;
template <>
struct StateElem<double> {
  static constexpr ElemType type = ElemType::F64;
  static constexpr size_t per = 1;
};
template <>
struct StateElem<int64_t> {
  static constexpr ElemType type = ElemType::I64;
  static constexpr size_t per = 1;
};
template <>
struct StateElem<uint32_t> {
  static constexpr ElemType type = ElemType::U32;
  static constexpr size_t per = 1;
};
template <>
struct StateElem<uint8_t> {
  static constexpr ElemType type = ElemType::U8;
  static constexpr size_t per = 1;
};
template <>
struct StateElem<Vec3> {
  static constexpr ElemType type = ElemType::F64;
  static constexpr size_t per = 3;
};
template <>
struct StateElem<Quat> {  // coefficients x, y, z, w (Eigen's storage order)
  static constexpr ElemType type = ElemType::F64;
  static constexpr size_t per = 4;
};

template <class T>
void put_array(StateWriter& w, const std::string& name, const std::vector<T>& v) {
  static_assert(sizeof(T) == StateElem<T>::per * (StateElem<T>::type == ElemType::U8    ? 1
                                                  : StateElem<T>::type == ElemType::U32 ? 4
                                                                                        : 8));
  w.put(name, StateElem<T>::type, v.empty() ? nullptr : static_cast<const void*>(v.data()),
        v.size() * StateElem<T>::per);
}

template <class T>
void put_value(StateWriter& w, const std::string& name, const T& v) {
  w.put(name, StateElem<T>::type, &v, StateElem<T>::per);
}

// Reads a vector; `expect` (if not SIZE_MAX) is the element count it must have.
template <class T>
void get_array(const StateReader& r, const std::string& name, std::vector<T>& v,
               size_t expect = SIZE_MAX) {
  const size_t n = r.count(name, StateElem<T>::type);
  if (n % StateElem<T>::per != 0)
    throw StateError("state array '" + name + "' has " + std::to_string(n) +
                     " numbers, not a multiple of " + std::to_string(StateElem<T>::per));
  const size_t elems = n / StateElem<T>::per;
  if (expect != SIZE_MAX && elems != expect)
    throw StateError("state array '" + name + "' has " + std::to_string(elems) +
                     " entries, expected " + std::to_string(expect));
  v.resize(elems);
  if (n > 0) r.get(name, StateElem<T>::type, v.data(), n);
}

template <class T>
T get_value(const StateReader& r, const std::string& name) {
  T v{};
  if (r.count(name, StateElem<T>::type) != StateElem<T>::per)
    throw StateError("state value '" + name + "' is not a single value");
  r.get(name, StateElem<T>::type, &v, StateElem<T>::per);
  return v;
}

// An archive in memory (both directions): tests compare two states array by array, the
// studio keeps a saved state without a file.
class MemoryArchive : public StateWriter, public StateReader {
 public:
  struct Array {
    ElemType type = ElemType::F64;
    size_t count = 0;
    std::vector<unsigned char> bytes;
  };
  void put(const std::string& name, ElemType type, const void* data, size_t count) override;
  size_t count(const std::string& name, ElemType type) const override;
  void get(const std::string& name, ElemType type, void* data, size_t count) const override;
  const std::map<std::string, Array>& arrays() const { return arrays_; }
  // Names of the arrays that differ between two archives (missing on either side too).
  static std::vector<std::string> differences(const MemoryArchive& a, const MemoryArchive& b);

 private:
  std::map<std::string, Array> arrays_;
};

size_t elem_size(ElemType t);

}  // namespace triax
