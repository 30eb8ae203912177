// A byte buffer for the MPI back end's messages (jobs out, results back): plain values,
// strings and vectors of trivially copyable structs, read back in the order written.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "app/studies/farm.hpp"

namespace triax::studies {

class Wire {
 public:
  Wire() = default;
  explicit Wire(std::vector<char> bytes) : b_(std::move(bytes)) {}
  const std::vector<char>& bytes() const { return b_; }
  size_t remaining() const { return b_.size() - at_; }  // bytes not read yet

  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    b_.insert(b_.end(), p, p + sizeof(T));
  }
  void put(const std::string& s) {
    put<uint64_t>(s.size());
    b_.insert(b_.end(), s.begin(), s.end());
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<uint64_t>(v.size());
    const char* p = reinterpret_cast<const char*>(v.data());
    b_.insert(b_.end(), p, p + v.size() * sizeof(T));
  }

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<uint64_t>();
    need(n);
    std::string s(b_.data() + at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<uint64_t>();
    // n comes from the message: compare it without multiplying (a huge n must not wrap).
    if (n > (b_.size() - at_) / sizeof(T)) throw std::runtime_error("truncated farm message");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), b_.data() + at_, n * sizeof(T));  // data() may be null
    at_ += n * sizeof(T);
    return v;
  }

 private:
  void need(size_t n) const {
    if (n > b_.size() - at_) throw std::runtime_error("truncated farm message");
  }
  std::vector<char> b_;
  size_t at_ = 0;
};

inline void put_result(Wire& w, const FarmResult& r) {
  w.put(r.id);
  w.put(static_cast<int32_t>(r.status));
  w.put(r.error);
  const TestSummary& s = r.summary;
  w.put(s.sigma3);
  w.put(s.macro);  // plain doubles
  w.put(s.initial_porosity);
  w.put(s.particles);
  w.put(s.steps);
  w.put(s.wall_seconds);
  w.put(s.status);
  w.put_vector(r.curve);
  w.put(r.wall_seconds);
  w.put(r.prepare_seconds);
  w.put(static_cast<int32_t>(r.worker));
  w.put(r.resumed_from_step);
  w.put(static_cast<int32_t>(r.checkpoints));
}

inline FarmResult get_result(Wire& w) {
  FarmResult r;
  r.id = w.get<int64_t>();
  r.status = static_cast<JobStatus>(w.get<int32_t>());
  r.error = w.get_string();
  TestSummary& s = r.summary;
  s.sigma3 = w.get<double>();
  s.macro = w.get<MacroParameters>();
  s.initial_porosity = w.get<double>();
  s.particles = w.get<int64_t>();
  s.steps = w.get<int64_t>();
  s.wall_seconds = w.get<double>();
  s.status = w.get_string();
  r.curve = w.get_vector<CurvePoint>();
  r.wall_seconds = w.get<double>();
  r.prepare_seconds = w.get<double>();
  r.worker = w.get<int32_t>();
  r.resumed_from_step = w.get<int64_t>();
  r.checkpoints = w.get<int32_t>();
  return r;
}

}  // namespace triax::studies
