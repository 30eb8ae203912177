// checkpoint.h5 (layout and atomic write in checkpoint_file.hpp), with HDF5's C API: the
// arrays are plain typed vectors, and every failure becomes a CheckpointError that says
// which file and which dataset.
#include "app/formats/checkpoint_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <vector>

#include "app/formats/hdf5_integrity.hpp"

namespace triax {

namespace fs = std::filesystem;

namespace {

struct Types {
  hid_t file, mem;
};
Types types_of(ElemType t) {
  switch (t) {
    case ElemType::F64:
      return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
    case ElemType::I64:
      return {H5T_STD_I64LE, H5T_NATIVE_INT64};
    case ElemType::U32:
      return {H5T_STD_U32LE, H5T_NATIVE_UINT32};
    case ElemType::U8:
      return {H5T_STD_U8LE, H5T_NATIVE_UINT8};
  }
  return {H5T_NATIVE_UINT8, H5T_NATIVE_UINT8};
}

// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0 && close) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
};

std::string hdf5_detail() {
  const std::string s = hdf5_error_stack();
  return s.empty() ? std::string("HDF5 error") : s;
}

void write_dataset(hid_t file, const std::string& path, ElemType type, const void* data,
                   size_t count, const std::string& file_path) {
  const hsize_t dims[1] = {count}, maxdims[1] = {H5S_UNLIMITED};
  Handle space(H5Screate_simple(1, dims, maxdims), H5Sclose);
  Handle dcpl(checksummed_dcpl(1, dims, elem_size(type)), H5Pclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl, 1);
  const Types t = types_of(type);
  Handle d(H5Dcreate2(file, path.c_str(), t.file, space, lcpl, dcpl, H5P_DEFAULT), H5Dclose);
  if (d.id < 0 || (count > 0 && H5Dwrite(d, t.mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    throw CheckpointError(file_path + ": writing " + path + ": " + hdf5_detail());
}

class FileWriter : public StateWriter {
 public:
  FileWriter(hid_t file, std::string file_path) : file_(file), path_(std::move(file_path)) {}
  void put(const std::string& name, ElemType type, const void* data, size_t count) override {
    if (name.empty() || name.find("..") != std::string::npos || name.front() == '/')
      throw CheckpointError(path_ + ": bad state array name '" + name + "'");
    write_dataset(file_, "/state/" + name, type, data, count, path_);
    bytes_ += count * elem_size(type);
  }
  size_t bytes() const { return bytes_; }

 private:
  hid_t file_;
  std::string path_;
  size_t bytes_ = 0;
};

void write_text(hid_t file, const std::string& name, const std::string& text,
                const std::string& path) {
  write_dataset(file, name, ElemType::U8, text.data(), text.size(), path);
}

void write_i64(hid_t file, const std::string& name, int64_t v, const std::string& path) {
  write_dataset(file, name, ElemType::I64, &v, 1, path);
}

void put_root_attr(hid_t file, const char* name, const std::string& text) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t, text.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(file, name, t, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.id >= 0) H5Awrite(a, t, text.c_str());
}

std::string hex(uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

void fsync_path(const std::string& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw CheckpointError(p + ": cannot open to sync: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && !directory) throw CheckpointError(p + ": fsync failed: " + std::strerror(err));
}

}  // namespace

std::string previous_checkpoint_path(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + "_prev" + p.extension().string())).string();
}

size_t write_checkpoint(const std::string& path, const std::string& config_toml,
                        const std::function<void(StateWriter&)>& fill,
                        const EngineVersion& engine) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp";
  size_t bytes = 0;
  {
    Handle fapl(integrity_fapl(true), H5Pclose);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (file.id < 0) throw CheckpointError(tmp + ": cannot create: " + hdf5_detail());
    write_i64(file, "/format_version", kCheckpointFormatVersion, tmp);
    write_i64(file, "/state_layout", engine.state_layout, tmp);
    write_i64(file, "/layout_fingerprint", static_cast<int64_t>(engine.layout_fingerprint), tmp);
    write_i64(file, "/physics_version", engine.physics, tmp);
    write_text(file, "/engine_version", engine_version_text(engine), tmp);
    write_text(file, "/config_toml", config_toml, tmp);
    put_root_attr(file, "format", "triax checkpoint " + std::to_string(kCheckpointFormatVersion));
    put_root_attr(file, "engine_version", engine_version_text(engine));
    FileWriter w(file, tmp);
    fill(w);
    bytes = w.bytes();
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0)
      throw CheckpointError(tmp + ": flush failed: " + hdf5_detail());
    const hid_t id = file.id;
    file.id = -1;
    if (H5Fclose(id) < 0) throw CheckpointError(tmp + ": close failed: " + hdf5_detail());
  }
  fsync_path(tmp, false);
  std::error_code ec;
  if (fs::exists(path, ec)) {
    // Keep the current one as _prev: a hard link first, so that checkpoint.h5 never
    // goes missing, then renamed over the old _prev.
    const std::string prev = previous_checkpoint_path(path), prev_tmp = prev + ".tmp";
    fs::remove(prev_tmp, ec);
    if (::link(path.c_str(), prev_tmp.c_str()) == 0) {
      if (::rename(prev_tmp.c_str(), prev.c_str()) != 0)
        throw CheckpointError(prev +
                              ": cannot keep the previous checkpoint: " + std::strerror(errno));
    } else {
      fs::copy_file(path, prev, fs::copy_options::overwrite_existing, ec);
    }
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0)
    throw CheckpointError(path + ": cannot rename " + tmp + ": " + std::strerror(errno));
  const fs::path dir = fs::path(path).parent_path();
  fsync_path(dir.empty() ? std::string(".") : dir.string(), true);
  return bytes;
}

// ======================= reader =======================

struct CheckpointReader::Impl {
  std::string path;
  hid_t file = -1;
  std::string engine, config;
  EngineVersion versions;
  struct Info {
    ElemType type;
    size_t count;
    std::vector<unsigned char> bytes;  // read (and checked) once, at open
  };
  std::map<std::string, Info> arrays;  // by state name

  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(path + ": " + what);
  }

  // Reads a whole 1-D dataset of `type`, naming it on any failure.
  std::vector<unsigned char> read(const std::string& dpath, ElemType type) const {
    Handle d(H5Dopen2(file, dpath.c_str(), H5P_DEFAULT), H5Dclose);
    if (d.id < 0) fail(dpath + ": missing or unreadable (" + hdf5_detail() + ")");
    Handle space(H5Dget_space(d), H5Sclose);
    if (H5Sget_simple_extent_ndims(space) != 1) fail(dpath + ": not a 1-D array");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    const Types t = types_of(type);
    Handle ft(H5Dget_type(d), H5Tclose);
    if (H5Tequal(ft, t.file) <= 0)
      fail(dpath + ": holds another type than " + std::string(elem_type_name(type)));
    if (n > (hsize_t(1) << 40) / elem_size(type)) fail(dpath + ": implausibly large");
    if (const std::string why = implausible_storage(d, double(n) * double(elem_size(type)));
        !why.empty())
      fail(dpath + ": damaged (" + why + ")");
    std::vector<unsigned char> bytes(n * elem_size(type));
    if (n > 0 && H5Dread(d, t.mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) {
      const std::string stack = hdf5_detail();
      fail(dpath + (hdf5_checksum_failed(stack) ? ": damaged (Fletcher-32 checksum mismatch)"
                                                : ": cannot be read (" + stack + ")"));
    }
    return bytes;
  }
  std::string text(const std::string& dpath) const {
    const std::vector<unsigned char> b = read(dpath, ElemType::U8);
    return std::string(b.begin(), b.end());
  }
  int64_t i64(const std::string& dpath) const {
    const std::vector<unsigned char> b = read(dpath, ElemType::I64);
    if (b.size() != 8) fail(dpath + ": not a single value");
    int64_t v;
    std::memcpy(&v, b.data(), 8);
    return v;
  }
};

namespace {
struct Walk {
  std::vector<std::string> datasets;
};
herr_t visit(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<Walk*>(data)->datasets.push_back(name);
  return 0;
}
}  // namespace

CheckpointReader::CheckpointReader(const std::string& path, bool verify)
    : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Impl& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) m.fail("no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) m.fail("not an HDF5 file (truncated or damaged?)");
  {
    Handle fapl(integrity_fapl(true), H5Pclose);
    m.file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
    // (read the error before the next call clears it)
    if (m.file < 0) m.fail("cannot open (truncated or damaged?): " + hdf5_detail());
  }
  if (H5Lexists(m.file, "/format_version", H5P_DEFAULT) <= 0)
    m.fail("not a triax checkpoint (no /format_version)");
  const int64_t format = m.i64("/format_version");
  if (format != kCheckpointFormatVersion)
    m.fail("checkpoint format version " + std::to_string(format) + ", this triax reads version " +
           std::to_string(kCheckpointFormatVersion));
  const int64_t layout = m.i64("/state_layout");
  if (layout != kStateLayoutVersion)
    m.fail("engine state layout " + std::to_string(layout) + ", this engine has layout " +
           std::to_string(kStateLayoutVersion) + ": its state cannot be read here");
  m.versions.state_layout = layout;
  // Files written before the fingerprint and the physics version: the layout number alone,
  // and physics version 0 (another engine).
  if (H5Lexists(m.file, "/layout_fingerprint", H5P_DEFAULT) > 0) {
    const auto print = static_cast<uint64_t>(m.i64("/layout_fingerprint"));
    if (print != state_layout_fingerprint())
      m.fail("state layout fingerprint " + hex(print) + ", this engine's is " +
             hex(state_layout_fingerprint()) + " (both layout " + std::to_string(layout) +
             "): its state cannot be read here");
  }
  m.versions.physics =
      H5Lexists(m.file, "/physics_version", H5P_DEFAULT) > 0 ? m.i64("/physics_version") : 0;
  m.engine = m.text("/engine_version");
  m.config = m.text("/config_toml");
  if (!verify) return;
  // Every dataset read once now: a damaged one is found before anything is restored.
  Walk walk;
  if (H5Ovisit(m.file, H5_INDEX_NAME, H5_ITER_INC, visit, &walk) < 0)
    m.fail("cannot list its datasets (damaged?): " + hdf5_detail());
  for (const std::string& name : walk.datasets) {
    if (name.rfind("state/", 0) != 0) continue;
    Handle d(H5Dopen2(m.file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (d.id < 0) m.fail("/" + name + ": cannot open: " + hdf5_detail());
    Handle ft(H5Dget_type(d), H5Tclose);
    ElemType type = ElemType::U8;
    bool known = false;
    for (ElemType t : {ElemType::F64, ElemType::I64, ElemType::U32, ElemType::U8})
      if (H5Tequal(ft, types_of(t).file) > 0) type = t, known = true;
    if (!known) m.fail("/" + name + ": of a type a checkpoint never holds");
    std::vector<unsigned char> b = m.read("/" + name, type);
    const size_t n = b.size() / elem_size(type);
    m.arrays[name.substr(6)] = {type, n, std::move(b)};
  }
}

CheckpointReader::~CheckpointReader() {
  if (impl_->file >= 0) H5Fclose(impl_->file);
}

const std::string& CheckpointReader::path() const {
  return impl_->path;
}
const std::string& CheckpointReader::engine_version() const {
  return impl_->engine;
}
const EngineVersion& CheckpointReader::engine() const {
  return impl_->versions;
}
const std::string& CheckpointReader::config_toml() const {
  return impl_->config;
}
bool CheckpointReader::has(const std::string& name) const {
  return impl_->arrays.count(name) > 0;
}

size_t CheckpointReader::count(const std::string& name, ElemType type) const {
  const auto it = impl_->arrays.find(name);
  if (it == impl_->arrays.end())
    throw StateError(impl_->path + ": state array '" + name + "' is missing");
  if (it->second.type != type)
    throw StateError(impl_->path + ": state array '" + name + "' holds " +
                     elem_type_name(it->second.type) + ", expected " + elem_type_name(type));
  return it->second.count;
}

void CheckpointReader::get(const std::string& name, ElemType type, void* data, size_t count) const {
  if (this->count(name, type) != count)
    throw StateError(impl_->path + ": state array '" + name + "' has another length");
  if (count > 0) std::memcpy(data, impl_->arrays.at(name).bytes.data(), count * elem_size(type));
}

}  // namespace triax
