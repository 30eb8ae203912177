// The layer's own view of libhdf5 (included by app/formats/hdf5/*.cpp only): the C types
// behind the layer's enums, and turning a failed call into a typed error with HDF5's reason.
// Version differences of libhdf5 are handled here and nowhere else.
#pragma once
#include <hdf5.h>

#include <string>
#include <type_traits>

#include "app/formats/hdf5/file.hpp"

namespace triax::h5::detail {

static_assert(std::is_same_v<hid_t, Id>, "h5::Id must be hid_t");

// Object and link queries, whose signatures changed in libhdf5 1.12.
#if H5_VERSION_GE(1, 12, 0)
using ObjectInfo = H5O_info2_t;
using LinkInfo = H5L_info2_t;
inline herr_t object_info(hid_t o, ObjectInfo* info, unsigned fields) {
  return H5Oget_info3(o, info, fields);
}
inline herr_t object_info_by_name(hid_t at, const char* name, ObjectInfo* info, unsigned fields) {
  return H5Oget_info_by_name3(at, name, info, fields, H5P_DEFAULT);
}
inline herr_t visit_objects(hid_t o, H5O_iterate2_t op, void* data, unsigned fields) {
  return H5Ovisit3(o, H5_INDEX_NAME, H5_ITER_INC, op, data, fields);
}
inline herr_t iterate_links(hid_t g, H5L_iterate2_t op, void* data) {
  return H5Literate2(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, op, data);
}
#else
using ObjectInfo = H5O_info_t;
using LinkInfo = H5L_info_t;
inline herr_t object_info(hid_t o, ObjectInfo* info, unsigned fields) {
  return H5Oget_info2(o, info, fields);
}
inline herr_t object_info_by_name(hid_t at, const char* name, ObjectInfo* info, unsigned fields) {
  return H5Oget_info_by_name2(at, name, info, fields, H5P_DEFAULT);
}
inline herr_t visit_objects(hid_t o, H5O_iterate_t op, void* data, unsigned fields) {
  return H5Ovisit2(o, H5_INDEX_NAME, H5_ITER_INC, op, data, fields);
}
inline herr_t iterate_links(hid_t g, H5L_iterate_t op, void* data) {
  return H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, op, data);
}
#endif

// Silences libhdf5's own printing of its error stack (errors become exceptions instead).
void quiet();
// The messages of the current HDF5 error stack, innermost first, "; "-separated (e.g.
// "data error detected by Fletcher32 checksum; ..."); empty if none.
std::string error_stack();
std::string innermost(const std::string& stack);
// The stack says a checksum failed (a damaged file).
bool checksum_failed(const std::string& stack);

// Throws E for `object`: "what (HDF5's innermost reason)". Read the stack before any other
// HDF5 call clears it.
template <class E = Error>
[[noreturn]] void fail(const std::string& object, const std::string& what) {
  const std::string why = innermost(error_stack());
  throw E(object, why.empty() ? what : what + " (" + why + ")");
}
// A new identifier, or fail(object, what).
inline Handle check(hid_t id, Handle::Kind kind, const std::string& object,
                    const std::string& what) {
  if (id < 0) fail(object, what);
  return Handle(id, kind);
}
inline void check(herr_t rc, const std::string& object, const std::string& what) {
  if (rc < 0) fail(object, what);
}

hid_t file_type(Elem e);  // predefined (never closed)
hid_t mem_type(Elem e);

// The file and memory types of a Type; owned ones are closed with this.
struct Types {
  Handle file_owned, mem_owned;
  hid_t file = -1, mem = -1;
};
Types types_of(const Type& t, const std::string& object);

// Reads all of dataset `d` (its plausibility checked) into `out` as `mem`, naming `object`.
void read_dataset(hid_t d, hid_t mem, void* out, const std::string& object);

// Releases what a read of variable-length strings allocated.
void reclaim_strings(hid_t type, hid_t space, void* buf);

}  // namespace triax::h5::detail
