// What the HDF5 layer writes and reads: element types, compound rows, how a dataset is
// stored, and whether a write may replace what is there. No libhdf5 header here.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace triax::h5 {

// Numbers are stored little-endian (H5T_STD_*LE, H5T_IEEE_F64LE) and read into the native
// type, so files read the same on any machine and in any language.
enum class Elem { F64, I64, I32, U64, U32, U8 };

template <class T>
constexpr Elem elem_of() {
  if constexpr (std::is_same_v<T, double>)
    return Elem::F64;
  else if constexpr (std::is_same_v<T, int64_t>)
    return Elem::I64;
  else if constexpr (std::is_same_v<T, int32_t>)
    return Elem::I32;
  else if constexpr (std::is_same_v<T, uint64_t>)
    return Elem::U64;
  else if constexpr (std::is_same_v<T, uint32_t>)
    return Elem::U32;
  else if constexpr (std::is_same_v<T, uint8_t>)
    return Elem::U8;
  else
    static_assert(!sizeof(T), "no HDF5 element type for this C++ type");
}
size_t elem_bytes(Elem e);

// One row of a compound table, described by its C++ struct: each member's name, offset
// and type. In the file the members are packed in this order (readers match them by name).
struct Member {
  std::string name;
  size_t offset;
  Elem type;
};
struct RowType {
  size_t size;  // sizeof the struct
  std::vector<Member> members;
};

// What a dataset holds: numbers, compound rows, or variable-length text (one string per
// element, passed as `const char*`).
struct Type {
  enum class Kind { Number, Row, VarText };
  Kind kind = Kind::Number;
  Elem elem = Elem::U8;
  const RowType* row = nullptr;
  Type(Elem e) : elem(e) {}                             // NOLINT: a number type is a type
  Type(const RowType& r) : kind(Kind::Row), row(&r) {}  // NOLINT
  static Type var_text() {
    Type t(Elem::U8);
    t.kind = Kind::VarText;
    return t;
  }
};

// How a text attribute is stored. Exact: fixed-length UTF-8 of the text's own size (what
// results.h5 uses: variable-length strings live in the global heap, which has no checksum);
// CString: fixed-length ASCII with its terminating NUL; Variable: variable-length ASCII.
enum class Text { Exact, CString, Variable };

// A write on a name that exists: Create refuses it (AlreadyExists), Overwrite replaces it.
enum class Mode { Create, Overwrite };

// How a dataset is laid out in the file.
struct Storage {
  bool checksummed = true;  // chunked along the first dimension, with Fletcher-32
  bool extendible = true;   // the first dimension may grow (append); needs chunks
  uint64_t chunk_rows = 0;  // rows per chunk; 0: about 256 KiB per chunk
  int deflate = 0;          // 1..9: shuffle, then deflate at that level
};
// Chunked, Fletcher-32, extendible: every dataset of results.h5 and checkpoint.h5.
inline constexpr Storage kChecksummed{};
// The same, of fixed size (a table that never grows).
inline constexpr Storage kChecksummedFixed{true, false, 0, 0};
// One contiguous block, fixed size, no checksum: plain tables for other tools.
inline constexpr Storage kContiguous{false, false, 0, 0};

// The file format a file is written in (integrity.hpp says why each is used).
enum class Format { Default, V18, V110 };

}  // namespace triax::h5
