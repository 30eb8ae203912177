// checkpoint.h5 (layout and atomic write in checkpoint_file.hpp), on the HDF5 layer: the
// arrays are plain typed vectors, and every failure becomes a CheckpointError that says
// which file and which dataset.
#include "app/formats/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "app/formats/hdf5/easy.hpp"
#include "engine/state_hash.hpp"

namespace triax {

namespace fs = std::filesystem;

namespace {

h5::Elem elem_of(ElemType t) {
  switch (t) {
    case ElemType::F64:
      return h5::Elem::F64;
    case ElemType::I64:
      return h5::Elem::I64;
    case ElemType::U32:
      return h5::Elem::U32;
    case ElemType::U8:
      return h5::Elem::U8;
  }
  return h5::Elem::U8;
}

void write_dataset(h5::File& file, const std::string& path, ElemType type, const void* data,
                   size_t count, const std::string& file_path) {
  try {
    file.create_dataset(path, elem_of(type), {count}, h5::kChecksummed, h5::Mode::Create)
        .write(data, elem_of(type));
  } catch (const h5::Error& e) {
    throw CheckpointError(file_path + ": writing " + e.what());
  }
}

class FileWriter : public StateWriter {
 public:
  FileWriter(h5::File& file, std::string file_path) : file_(file), path_(std::move(file_path)) {}
  void put(const std::string& name, ElemType type, const void* data, size_t count) override {
    if (name.empty() || name.find("..") != std::string::npos || name.front() == '/')
      throw CheckpointError(path_ + ": bad state array name '" + name + "'");
    write_dataset(file_, "/state/" + name, type, data, count, path_);
    bytes_ += count * elem_size(type);
  }
  size_t bytes() const { return bytes_; }

 private:
  h5::File& file_;
  std::string path_;
  size_t bytes_ = 0;
};

void write_text(h5::File& file, const std::string& name, const std::string& text,
                const std::string& path) {
  write_dataset(file, name, ElemType::U8, text.data(), text.size(), path);
}

void write_i64(h5::File& file, const std::string& name, int64_t v, const std::string& path) {
  write_dataset(file, name, ElemType::I64, &v, 1, path);
}

void put_root_attr(h5::File& file, const char* name, const std::string& text) {
  file.set_attribute(name, text, h5::Mode::Create, h5::Text::CString);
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
  const std::string tmp = path + ".tmp";
  size_t bytes = 0;
  {
    std::optional<h5::File> opened;
    try {
      opened.emplace(h5::File::create(tmp, h5::Format::V110, true));
    } catch (const h5::Error& e) {
      throw CheckpointError(e.what());
    }
    h5::File& file = *opened;
    write_i64(file, "/format_version", kCheckpointFormatVersion, tmp);
    write_i64(file, "/state_layout", engine.state_layout, tmp);
    write_i64(file, "/layout_fingerprint", static_cast<int64_t>(engine.layout_fingerprint), tmp);
    write_i64(file, "/physics_version", engine.physics, tmp);
    write_text(file, "/engine_version", engine_version_text(engine), tmp);
    write_text(file, "/config_toml", config_toml, tmp);
    try {
      put_root_attr(file, "format", "triax checkpoint " + std::to_string(kCheckpointFormatVersion));
      put_root_attr(file, "engine_version", engine_version_text(engine));
    } catch (const h5::Error&) {
      // only for people reading the file with h5dump: the datasets above hold the same
    }
    FileWriter w(file, tmp);
    fill(w);
    bytes = w.bytes();
    try {
      file.flush();
      file.close();
    } catch (const h5::Error& e) {
      throw CheckpointError(e.what());
    }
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
  std::optional<h5::File> file;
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
    try {
      const h5::Dataset d = file->dataset(dpath);
      const std::vector<uint64_t> shape = d.shape();
      if (shape.size() != 1) fail(dpath + ": not a 1-D array");
      if (!d.holds(elem_of(type)))
        fail(dpath + ": holds another type than " + std::string(elem_type_name(type)));
      if (shape[0] > (uint64_t(1) << 40) / elem_size(type)) fail(dpath + ": implausibly large");
      std::vector<unsigned char> bytes(shape[0] * elem_size(type));
      d.read(bytes.data(), elem_of(type));  // storage checked first, then Fletcher-32
      return bytes;
    } catch (const h5::Error& e) {  // missing, unreadable or damaged: e names dpath
      fail(e.what());
    }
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

CheckpointReader::CheckpointReader(const std::string& path, bool verify)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) m.fail("no such file");
  if (!h5::File::is_hdf5(path)) m.fail("not an HDF5 file (truncated or damaged?)");
  try {
    m.file.emplace(h5::File::open(path, h5::Format::V110));
  } catch (const h5::Error& e) {
    m.fail("cannot open (truncated or damaged?): " + std::string(e.what()));
  }
  if (!m.file->has("/format_version")) m.fail("not a triax checkpoint (no /format_version)");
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
  if (m.file->has("/layout_fingerprint")) {
    const auto print = static_cast<uint64_t>(m.i64("/layout_fingerprint"));
    if (print != state_layout_fingerprint())
      m.fail("state layout fingerprint " + hex_digest(print) + ", this engine's is " +
             hex_digest(state_layout_fingerprint()) + " (both layout " + std::to_string(layout) +
             "): its state cannot be read here");
  }
  m.versions.physics = m.file->has("/physics_version") ? m.i64("/physics_version") : 0;
  m.engine = m.text("/engine_version");
  m.config = m.text("/config_toml");
  if (!verify) return;
  // Every dataset read once now: a damaged one is found before anything is restored.
  std::vector<std::string> datasets;
  try {
    datasets = m.file->datasets_below();
  } catch (const h5::Error& e) {
    m.fail(e.what());
  }
  for (const std::string& name : datasets) {
    if (name.rfind("state/", 0) != 0) continue;
    std::optional<ElemType> type;
    try {
      const std::optional<h5::Elem> e = m.file->dataset("/" + name).elem();
      for (ElemType t : {ElemType::F64, ElemType::I64, ElemType::U32, ElemType::U8})
        if (e == elem_of(t)) type = t;
    } catch (const h5::Error& e) {
      m.fail(e.what());
    }
    if (!type) m.fail("/" + name + ": of a type a checkpoint never holds");
    std::vector<unsigned char> b = m.read("/" + name, *type);
    const size_t n = b.size() / elem_size(*type);
    m.arrays[name.substr(6)] = {*type, n, std::move(b)};
  }
}

CheckpointReader::~CheckpointReader() = default;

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
