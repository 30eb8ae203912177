#include "app/studio/replay_source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "app/formats/results_file.hpp"
#include "app/studies/wire.hpp"
#include "app/studio/helper_process.hpp"

extern char** environ;

namespace triax::studio {

namespace {

using studies::Wire;

// --- protocol ------------------------------------------------------------------------
// Request: RequestHeader. Reply: ReplyHeader + `length` payload bytes (a Wire buffer).
constexpr uint32_t kRequestMagic = 0x51585254;  // "TRXQ"
constexpr uint32_t kReplyMagic = 0x52585254;    // "TRXR"
enum Kind : uint32_t {
  kHello = 1,
  kCurve = 2,
  kConfig = 3,
  kSummary = 4,
  kSnapshot = 5,
  kError = 99
};

struct RequestHeader {
  uint32_t magic = kRequestMagic;
  uint32_t kind = 0;
  uint64_t arg = 0;  // snapshot index
};
struct ReplyHeader {
  uint32_t magic = kReplyMagic;
  uint32_t kind = 0;
  uint64_t arg = 0;  // echo of the request's; for kHello the snapshot count
  uint64_t length = 0;
};

const char* kind_name(uint32_t k) {
  switch (k) {
    case kHello:
      return "opening";
    case kCurve:
      return "curve";
    case kConfig:
      return "config";
    case kSummary:
      return "summary";
    case kSnapshot:
      return "snapshot";
    default:
      return "unknown";
  }
}

// A refusal the helper reported itself (e.g. verify()'s message): shown as it is.
struct HelperRefusal : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The channel broke (helper gone, timeout, garbage): the source fails.
struct ChannelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == ENOTSOCK) {  // the helper's stdout may be a pipe in tests
        const ssize_t w2 = write(fd, p, n);
        if (w2 < 0 && errno == EINTR) continue;
        if (w2 <= 0) return false;
        p += w2;
        n -= static_cast<size_t>(w2);
        continue;
      }
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// Blocking read of exactly n bytes; false on end of file or error.
bool read_all(int fd, void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

// --- snapshot on the wire: flat arrays of plain values --------------------------------
void put_snapshot(Wire& w, const Snapshot& s) {
  const size_t n = s.radii.size();
  w.put(s.step);
  w.put(s.time);
  std::vector<double> pos(3 * n), vel(3 * n), ang(3 * n), q(4 * n);
  for (size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      pos[3 * i + d] = s.positions[i][d];
      vel[3 * i + d] = s.velocities[i][d];
      ang[3 * i + d] = s.angular_velocities[i][d];
    }
    const Quat& o = s.orientations[i];
    q[4 * i] = o.w();
    q[4 * i + 1] = o.x();
    q[4 * i + 2] = o.y();
    q[4 * i + 3] = o.z();
  }
  w.put_vector(s.radii);
  w.put_vector(pos);
  w.put_vector(q);
  w.put_vector(vel);
  w.put_vector(ang);
  const size_t nc = s.contacts.size();
  std::vector<uint32_t> a(nc), b(nc);
  std::vector<double> normal(3 * nc), fn(nc), ft(3 * nc), moment(3 * nc), ratio(nc);
  std::vector<uint8_t> sliding(nc);
  for (size_t i = 0; i < nc; ++i) {
    const SnapshotContact& c = s.contacts[i];
    a[i] = c.a;
    b[i] = c.b;
    fn[i] = c.fn;
    ratio[i] = c.rolling_ratio;
    sliding[i] = c.sliding ? 1 : 0;
    for (int d = 0; d < 3; ++d) {
      normal[3 * i + d] = c.normal[d];
      ft[3 * i + d] = c.ft[d];
      moment[3 * i + d] = c.moment[d];
    }
  }
  w.put_vector(a);
  w.put_vector(b);
  w.put_vector(normal);
  w.put_vector(fn);
  w.put_vector(ft);
  w.put_vector(moment);
  w.put_vector(ratio);
  w.put_vector(sliding);
  for (const SnapshotWall& wall : s.walls) {
    w.put<int32_t>(wall.axis);
    w.put<int32_t>(wall.side);
    w.put(wall.position);
    w.put(wall.force);
    w.put(wall.stress);
  }
  w.put(s.observables);  // plain doubles and int64s
  w.put(s.test.stage);
  w.put(s.test.axial_strain);
  w.put(s.test.volumetric_strain);
  w.put(s.test.sigma1);
  w.put(s.test.sigma3);
  w.put(s.test.deviator);
}

void expect(bool ok, const char* what) {
  if (!ok) throw ChannelError(std::string("malformed snapshot from the replay helper: ") + what);
}

// Reads a snapshot back and checks it whole: array lengths against the particle and
// contact counts, contact ids against the particle count, finite geometry, wall codes.
Snapshot get_snapshot(Wire& w) {
  Snapshot s;
  s.step = w.get<int64_t>();
  s.time = w.get<double>();
  s.radii = w.get_vector<double>();
  const size_t n = s.radii.size();
  const auto pos = w.get_vector<double>();
  const auto q = w.get_vector<double>();
  const auto vel = w.get_vector<double>();
  const auto ang = w.get_vector<double>();
  expect(pos.size() == 3 * n && vel.size() == 3 * n && ang.size() == 3 * n && q.size() == 4 * n,
         "particle arrays of different lengths");
  for (double r : s.radii) expect(std::isfinite(r) && r > 0, "a radius that is not positive");
  for (double x : pos) expect(std::isfinite(x), "a position that is not finite");
  s.positions.resize(n);
  s.velocities.resize(n);
  s.angular_velocities.resize(n);
  s.orientations.resize(n);
  for (size_t i = 0; i < n; ++i) {
    s.positions[i] = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    s.velocities[i] = Vec3(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]);
    s.angular_velocities[i] = Vec3(ang[3 * i], ang[3 * i + 1], ang[3 * i + 2]);
    s.orientations[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
  }
  const auto a = w.get_vector<uint32_t>();
  const size_t nc = a.size();
  const auto b = w.get_vector<uint32_t>();
  const auto normal = w.get_vector<double>();
  const auto fn = w.get_vector<double>();
  const auto ft = w.get_vector<double>();
  const auto moment = w.get_vector<double>();
  const auto ratio = w.get_vector<double>();
  const auto sliding = w.get_vector<uint8_t>();
  expect(b.size() == nc && normal.size() == 3 * nc && fn.size() == nc && ft.size() == 3 * nc &&
             moment.size() == 3 * nc && ratio.size() == nc && sliding.size() == nc,
         "contact arrays of different lengths");
  s.contacts.resize(nc);
  for (size_t i = 0; i < nc; ++i) {
    expect(a[i] < n && b[i] < n, "a contact between particles that do not exist");
    s.contacts[i] = {a[i],
                     b[i],
                     Vec3(normal[3 * i], normal[3 * i + 1], normal[3 * i + 2]),
                     fn[i],
                     Vec3(ft[3 * i], ft[3 * i + 1], ft[3 * i + 2]),
                     Vec3(moment[3 * i], moment[3 * i + 1], moment[3 * i + 2]),
                     ratio[i],
                     sliding[i] != 0};
  }
  for (SnapshotWall& wall : s.walls) {
    wall.axis = w.get<int32_t>();
    wall.side = w.get<int32_t>();
    expect(wall.axis >= 0 && wall.axis < 3 && (wall.side == 0 || wall.side == 1),
           "a wall code out of range");
    wall.position = w.get<double>();
    wall.force = w.get<double>();
    wall.stress = w.get<double>();
  }
  s.observables = w.get<SnapshotObservables>();
  s.test.stage = w.get_string();
  expect(s.test.stage.size() <= 64, "a stage name of more than 64 bytes");
  s.test.axial_strain = w.get<double>();
  s.test.volumetric_strain = w.get<double>();
  s.test.sigma1 = w.get<double>();
  s.test.sigma3 = w.get<double>();
  s.test.deviator = w.get<double>();
  return s;
}

// --- the helper's side ------------------------------------------------------------------
bool send_reply(int fd, uint32_t kind, uint64_t arg, const std::vector<char>& payload) {
  ReplyHeader h;
  h.kind = kind;
  h.arg = arg;
  h.length = payload.size();
  return write_all(fd, &h, sizeof h) && write_all(fd, payload.data(), payload.size());
}

bool send_error(int fd, const std::string& why) {
  Wire w;
  w.put(why);
  return send_reply(fd, kError, 0, w.bytes());
}

int env_int(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return -1;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (end && *end == 0 && n >= 0 && n < INT_MAX) ? static_cast<int>(n) : -1;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int run_replay_helper(const std::string& path, int in_fd, int out_fd) {
  const int kill_after = env_int("TRIAX_REPLAY_HELPER_KILL_AFTER");
  const int garbage_after = env_int("TRIAX_REPLAY_HELPER_GARBAGE_AFTER");
  std::unique_ptr<ResultsReader> reader;
  try {
    reader = std::make_unique<ResultsReader>(path);
    reader->verify();  // a damaged file is refused whole, naming the dataset
    if (!send_reply(out_fd, kHello, reader->snapshot_count(), {})) return 1;
  } catch (const std::exception& e) {
    send_error(out_fd, e.what());
    return 2;
  }
  for (int served = 0;; ++served) {
    RequestHeader q;
    if (!read_all(in_fd, &q, sizeof q)) return 0;  // the studio closed the replay
    if (q.magic != kRequestMagic) return 2;
    if (kill_after >= 0 && served >= kill_after) raise(SIGKILL);
    if (garbage_after >= 0 && served >= garbage_after) {
      // A header that claims more than any limit, then bytes that mean nothing.
      ReplyHeader h;
      h.kind = q.kind;
      h.arg = q.arg;
      h.length = ~uint64_t{0} / 2;
      const std::array<char, 64> junk{'g', 'a', 'r', 'b', 'a', 'g', 'e'};
      write_all(out_fd, &h, sizeof h);
      write_all(out_fd, junk.data(), junk.size());
      continue;
    }
    try {
      Wire w;
      switch (q.kind) {
        case kCurve:
          w.put_vector(reader->curve());
          break;
        case kConfig:
          w.put(reader->config_toml());
          break;
        case kSummary: {
          const auto s = reader->summary();
          w.put<uint8_t>(s ? 1 : 0);
          w.put(s ? s->sigma3 : 0.0);
          break;
        }
        case kSnapshot:
          put_snapshot(w, reader->snapshot(q.arg));
          break;
        default:
          throw std::runtime_error("unknown request " + std::to_string(q.kind));
      }
      if (!send_reply(out_fd, q.kind, q.arg, w.bytes())) return 1;
    } catch (const std::exception& e) {
      if (!send_error(out_fd, e.what())) return 1;
    }
  }
}

int replay_helper_main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "triax-studio: %s FILE (used by the studio itself)\n", kReplayHelperFlag);
    return 2;
  }
  // Replies go to a private copy of stdout; stdout itself now points at stderr, so that
  // nothing printed by a library can mix into the replies.
  const int out = dup(STDOUT_FILENO);
  if (out < 0 || dup2(STDERR_FILENO, STDOUT_FILENO) < 0) return 1;
  std::signal(SIGPIPE, SIG_DFL);  // the studio gone: end quietly
  // The death signal follows the thread that started the helper: ReplaySource is made on
  // the GUI thread.
  become_helper_process();
  const int rc = run_replay_helper(argv[2], STDIN_FILENO, out);
  close(out);
  return rc;
}

std::vector<char> encode_replay_snapshot(const Snapshot& s) {
  Wire w;
  put_snapshot(w, s);
  return w.bytes();
}

Snapshot decode_replay_snapshot(std::vector<char> bytes) {
  Wire w(std::move(bytes));
  Snapshot s = get_snapshot(w);
  if (w.remaining() != 0) throw std::runtime_error("trailing bytes after the snapshot");
  return s;
}

// --- the studio's side -------------------------------------------------------------------

const char* replay_state_name(ReplaySource::State s) {
  switch (s) {
    case ReplaySource::State::Opening:
      return "opening";
    case ReplaySource::State::Ready:
      return "open";
    case ReplaySource::State::Failed:
      return "failed";
  }
  return "?";
}

ReplaySource::ReplaySource(std::string path, ReplaySourceOptions options)
    : path_(std::move(path)), opt_(std::move(options)) {
  // This very executable, even if its file was replaced since (an upgrade while it runs).
  if (opt_.helper.empty()) opt_.helper = {"/proc/self/exe", kReplayHelperFlag};
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    fail(std::string("cannot create the replay helper's socket: ") + std::strerror(errno));
    return;
  }
  std::vector<std::string> args = opt_.helper;
  args.push_back(path_);
  std::vector<char*> argv;
  const std::string exec_path = args[0];
  if (exec_path == "/proc/self/exe") args[0] = self_executable();  // its name in ps, messages
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The helper's stdin and stdout are its end of the socket (dup2 clears close-on-exec),
  // stderr the studio's.
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&fa, sv[1], STDOUT_FILENO);
  // Descriptors the studio opened without close-on-exec (e.g. a results file being saved)
  // are not the helper's business.
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exec_path.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(sv[1]);
  if (rc != 0) {
    close(sv[0]);
    fail("cannot start the replay helper " + args[0] + ": " + std::strerror(rc));
    return;
  }
  fd_ = sv[0];
  pid_ = pid;
  worker_ = std::thread([this] { run(); });
}

ReplaySource::~ReplaySource() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
    if (pid_ > 0 && !reaped_) kill(pid_, SIGKILL);  // wakes a worker waiting on the socket
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (pid_ > 0 && !reaped_) {
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  if (fd_ >= 0) close(fd_);
}

ReplaySource::State ReplaySource::state() const {
  std::lock_guard<std::mutex> lock(m_);
  return state_;
}
std::string ReplaySource::error() const {
  std::lock_guard<std::mutex> lock(m_);
  return error_;
}
std::shared_ptr<const ReplayInfo> ReplaySource::info() const {
  std::lock_guard<std::mutex> lock(m_);
  return info_;
}
pid_t ReplaySource::helper_pid() const {
  std::lock_guard<std::mutex> lock(m_);
  return pid_;
}
int ReplaySource::requests_answered() const {
  std::lock_guard<std::mutex> lock(m_);
  return answered_;
}

void ReplaySource::request_snapshot(size_t k) {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (state_ == State::Failed || (info_ && k >= info_->snapshots)) return;
    wanted_ = k;
  }
  cv_.notify_all();
}

std::optional<ReplayFrame> ReplaySource::take_frame() {
  std::lock_guard<std::mutex> lock(m_);
  std::optional<ReplayFrame> f = std::move(frame_);
  frame_.reset();
  return f;
}

bool ReplaySource::snapshot_pending() const {
  std::lock_guard<std::mutex> lock(m_);
  return state_ != State::Failed && (wanted_.has_value() || in_flight_);
}

bool ReplaySource::wait_settled(double seconds) const {
  std::unique_lock<std::mutex> lock(m_);
  return cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] {
    return state_ == State::Failed ||
           (state_ == State::Ready && !wanted_.has_value() && !in_flight_);
  });
}

void ReplaySource::fail(const std::string& why) {
  std::lock_guard<std::mutex> lock(m_);
  if (state_ != State::Failed && !stop_) {
    state_ = State::Failed;
    error_ = why;
  }
  if (pid_ > 0 && !reaped_) kill(pid_, SIGKILL);
  cv_.notify_all();
}

// Called when the socket ended: how the helper ended (reaps it; kills it if it lingers).
std::string ReplaySource::child_end_reason() {
  // waitpid and kill only under m_, together with reaped_: the destructor's kill must never
  // reach a pid that has been reaped (and may have been reused).
  int status = 0;
  pid_t got = 0;
  bool closing = false;
  for (int i = 0; i < 200 && got == 0 && !closing; ++i) {  // ~2 s for a helper that is exiting
    {
      std::lock_guard<std::mutex> lock(m_);
      if (reaped_) return "the replay helper's channel closed";
      closing = stop_;  // the studio is closing the replay: do not make it wait
      got = waitpid(pid_, &status, WNOHANG);
      if (got == pid_) reaped_ = true;
    }
    if (got == 0 && !closing) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (got == 0) {
    std::lock_guard<std::mutex> lock(m_);
    kill(pid_, SIGKILL);
    while ((got = waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
    }
    if (got == pid_) reaped_ = true;
  }
  if (got != pid_) return "the replay helper's channel closed";
  if (WIFSIGNALED(status))
    return "the replay helper died reading it (signal " + std::to_string(WTERMSIG(status)) + ", " +
           strsignal(WTERMSIG(status)) + ")";
  return "the replay helper ended unexpectedly (exit " + std::to_string(WEXITSTATUS(status)) + ")";
}

void ReplaySource::run() {
  // One reply within `timeout` seconds: header, size check, payload. An error reply is a
  // refusal (HelperRefusal); anything else that is not the expected answer breaks the channel.
  auto read_exact = [&](void* data, size_t n, std::chrono::steady_clock::time_point t0,
                        double timeout) {
    char* p = static_cast<char*>(data);
    while (n > 0) {
      const double left = timeout - seconds_since(t0);
      if (left <= 0)
        throw ChannelError("the replay helper did not answer in " +
                           std::to_string(static_cast<int>(timeout)) + " s");
      pollfd pfd{fd_, POLLIN, 0};
      const int pr = poll(&pfd, 1, static_cast<int>(std::min(left, 0.5) * 1000) + 1);
      if (pr < 0 && errno != EINTR) throw ChannelError(std::strerror(errno));
      if (pr <= 0) continue;
      const ssize_t r = read(fd_, p, n);
      if (r < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (r <= 0) throw ChannelError(child_end_reason());
      p += r;
      n -= static_cast<size_t>(r);
    }
  };
  auto reply = [&](uint32_t kind, uint64_t arg, double timeout) {
    const auto t0 = std::chrono::steady_clock::now();
    ReplyHeader h;
    read_exact(&h, sizeof h, t0, timeout);
    if (h.magic != kReplyMagic)
      throw ChannelError(std::string("the replay helper sent garbage instead of the ") +
                         kind_name(kind));
    if (h.length > opt_.max_message_bytes)
      throw ChannelError(std::string("the replay helper's ") + kind_name(kind) + " reply claims " +
                         std::to_string(h.length) + " bytes (limit " +
                         std::to_string(opt_.max_message_bytes) + ")");
    std::vector<char> payload(h.length);
    read_exact(payload.data(), payload.size(), t0, timeout);
    Wire w(std::move(payload));
    if (h.kind == kError) {
      std::string why;
      try {
        why = w.get_string();
      } catch (const std::exception&) {
        throw ChannelError("the replay helper sent a malformed error reply");
      }
      if (why.size() > 4096) why.resize(4096);
      throw HelperRefusal(why);
    }
    if (h.kind != kind || (kind != kHello && h.arg != arg))
      throw ChannelError(std::string("the replay helper answered out of turn (") +
                         kind_name(h.kind) + " for " + kind_name(kind) + ")");
    return std::make_pair(h, std::move(w));
  };
  auto ask = [&](uint32_t kind, uint64_t arg) {
    RequestHeader q;
    q.kind = kind;
    q.arg = arg;
    if (!write_all(fd_, &q, sizeof q)) throw ChannelError(child_end_reason());
    auto r = reply(kind, arg, opt_.request_timeout_s);
    std::lock_guard<std::mutex> lock(m_);
    ++answered_;
    return r;
  };
  auto parse = [&](const char* what, auto&& f) {
    try {
      return f();
    } catch (const ChannelError&) {
      throw;
    } catch (const std::exception&) {
      throw ChannelError(std::string("the replay helper's ") + what + " reply does not parse");
    }
  };
  auto fetch_snapshot = [&](size_t k) {
    auto r = ask(kSnapshot, k);
    Wire& w = r.second;
    Snapshot s = parse("snapshot", [&] { return get_snapshot(w); });
    if (w.remaining() != 0) throw ChannelError("the replay helper's snapshot reply is too long");
    return std::make_shared<const Snapshot>(std::move(s));
  };

  try {
    auto info = std::make_shared<ReplayInfo>();
    {
      const auto r = reply(kHello, 0, opt_.open_timeout_s);
      const ReplyHeader& h = r.first;
      if (h.arg > 10'000'000)
        throw ChannelError("the replay helper claims an absurd snapshot count");
      info->snapshots = static_cast<size_t>(h.arg);
    }
    {
      auto r = ask(kCurve, 0);
      Wire& w = r.second;
      info->curve = parse("curve", [&] { return w.get_vector<CurvePoint>(); });
    }
    {
      auto r = ask(kConfig, 0);
      Wire& w = r.second;
      info->config_toml = parse("config", [&] { return w.get_string(); });
    }
    {
      auto r = ask(kSummary, 0);
      Wire& w = r.second;
      parse("summary", [&] {
        const bool has = w.get<uint8_t>() != 0;
        const double s3 = w.get<double>();
        if (has) info->summary_sigma3 = s3;
        return 0;
      });
    }
    if (info->snapshots > 0) {
      info->first = fetch_snapshot(0);
      info->first_fabric = std::make_shared<const Fabric>(compute_fabric(*info->first));
    }
    {
      std::lock_guard<std::mutex> lock(m_);
      if (stop_) return;
      info_ = std::move(info);
      state_ = State::Ready;
    }
    cv_.notify_all();

    for (;;) {
      size_t k = 0;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return stop_ || wanted_.has_value(); });
        if (stop_) return;
        k = *wanted_;
        wanted_.reset();
        in_flight_ = true;
      }
      ReplayFrame f;
      f.index = k;
      f.snapshot = fetch_snapshot(k);
      f.fabric = std::make_shared<const Fabric>(compute_fabric(*f.snapshot));
      {
        std::lock_guard<std::mutex> lock(m_);
        frame_ = std::move(f);
        in_flight_ = false;
      }
      cv_.notify_all();
    }
  } catch (const HelperRefusal& e) {
    fail(e.what());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  std::lock_guard<std::mutex> lock(m_);
  in_flight_ = false;
}

}  // namespace triax::studio
