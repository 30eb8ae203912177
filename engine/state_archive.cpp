#include "engine/state_archive.hpp"

namespace triax {

const char* elem_type_name(ElemType t) {
  switch (t) {
    case ElemType::F64:
      return "float64";
    case ElemType::I64:
      return "int64";
    case ElemType::U32:
      return "uint32";
    case ElemType::U8:
      return "uint8";
  }
  return "?";
}

size_t elem_size(ElemType t) {
  switch (t) {
    case ElemType::F64:
    case ElemType::I64:
      return 8;
    case ElemType::U32:
      return 4;
    case ElemType::U8:
      return 1;
  }
  return 0;
}

void MemoryArchive::put(const std::string& name, ElemType type, const void* data, size_t count) {
  Array& a = arrays_[name];
  a.type = type;
  a.count = count;
  a.bytes.resize(count * elem_size(type));
  if (count > 0) std::memcpy(a.bytes.data(), data, a.bytes.size());
}

size_t MemoryArchive::count(const std::string& name, ElemType type) const {
  const auto it = arrays_.find(name);
  if (it == arrays_.end()) throw StateError("state array '" + name + "' is missing");
  if (it->second.type != type)
    throw StateError("state array '" + name + "' holds " + elem_type_name(it->second.type) +
                     ", expected " + elem_type_name(type));
  return it->second.count;
}

void MemoryArchive::get(const std::string& name, ElemType type, void* data, size_t count) const {
  if (this->count(name, type) != count)
    throw StateError("state array '" + name + "' has " + std::to_string(arrays_.at(name).count) +
                     " numbers, expected " + std::to_string(count));
  if (count > 0) std::memcpy(data, arrays_.at(name).bytes.data(), count * elem_size(type));
}

std::vector<std::string> MemoryArchive::differences(const MemoryArchive& a,
                                                    const MemoryArchive& b) {
  std::vector<std::string> out;
  for (const auto& [name, x] : a.arrays_) {
    const auto it = b.arrays_.find(name);
    if (it == b.arrays_.end() || it->second.type != x.type || it->second.bytes != x.bytes)
      out.push_back(name);
  }
  for (const auto& [name, y] : b.arrays_)
    if (!a.arrays_.count(name)) out.push_back(name);
  return out;
}

}  // namespace triax
