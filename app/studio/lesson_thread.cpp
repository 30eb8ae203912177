#include "app/studio/lesson_thread.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace triax::studio {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kChunkTargetMs = 20;  // command latency
constexpr double kPublishHz = 20;
}  // namespace

const char* lesson_state_name(LessonState s) {
  switch (s) {
    case LessonState::Idle:
      return "idle";
    case LessonState::Running:
      return "running";
    case LessonState::Paused:
      return "paused";
    case LessonState::Finished:
      return "finished";
    case LessonState::Failed:
      return "failed";
  }
  return "?";
}

LessonThread::LessonThread() : view_(std::make_shared<LessonView>()) {
  thread_ = std::thread([this] { loop(); });
}

LessonThread::~LessonThread() {
  {
    std::lock_guard lk(mu_);
    quit_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LessonThread::send(Command c) {
  {
    std::lock_guard lk(mu_);
    queue_.push_back(std::move(c));
  }
  cv_.notify_all();
}

void LessonThread::start(const LessonInfo& info, const LessonParameters& p, double pace) {
  Command c{Command::Kind::Start, info, p, pace, {}, 0};
  send(std::move(c));
}
void LessonThread::pause() {
  send({Command::Kind::Pause, {}, {}, 0, {}, 0});
}
void LessonThread::resume() {
  send({Command::Kind::Resume, {}, {}, 0, {}, 0});
}
void LessonThread::stop() {
  send({Command::Kind::Stop, {}, {}, 0, {}, 0});
}
void LessonThread::set_live(const std::string& key, double v) {
  send({Command::Kind::SetLive, {}, {}, 0, key, v});
}

std::shared_ptr<const LessonView> LessonThread::view() const {
  std::lock_guard lk(mu_);
  return view_;
}

void LessonThread::apply(Command& c) {
  switch (c.kind) {
    case Command::Kind::Start:
      lesson_.reset();
      ++run_id_;
      name_ = c.info.name;
      pace_ = c.pace;
      wall_ = 0;
      rate_ = 0;
      chunk_ = 100;
      error_.clear();
      try {
        lesson_ = c.info.make(c.params);
        state_ = LessonState::Running;
      } catch (const std::exception& e) {
        error_ = e.what();
        state_ = LessonState::Failed;
      }
      break;
    case Command::Kind::Pause:
      if (state_ == LessonState::Running) state_ = LessonState::Paused;
      break;
    case Command::Kind::Resume:
      if (state_ == LessonState::Paused) state_ = LessonState::Running;
      break;
    case Command::Kind::Stop:
      lesson_.reset();
      state_ = LessonState::Idle;
      ++run_id_;
      break;
    case Command::Kind::SetLive:
      if (!lesson_) break;
      try {
        lesson_->set_live(c.key, c.value);
        error_.clear();
      } catch (const std::exception& e) {
        error_ = e.what();
      }
      break;
  }
}

void LessonThread::publish() {
  auto v = std::make_shared<LessonView>();
  v->run_id = run_id_;
  v->name = name_;
  v->state = state_;
  v->error = error_;
  v->wall_seconds = wall_;
  v->steps_per_second = rate_;
  if (lesson_) {
    v->fraction = lesson_->fraction_done();
    v->simulated_seconds = lesson_->simulated_time();
    v->steps = lesson_->steps();
    v->status = lesson_->status_lines();
    v->snapshot = std::make_shared<const Snapshot>(lesson_->snapshot());
    v->scene = std::make_shared<const LessonScene>(lesson_->scene());
    v->plot = std::make_shared<const LessonPlot>(lesson_->plot());
    v->extra_plots = lesson_->extra_plots();
    v->parameters = lesson_->parameters();
    if (lesson_->finished()) v->checks = lesson_->checks();
  }
  std::lock_guard lk(mu_);
  view_ = std::move(v);
}

void LessonThread::loop() {
  auto last_publish = Clock::now() - std::chrono::seconds(1);
  for (;;) {
    std::deque<Command> cmds;
    {
      std::unique_lock lk(mu_);
      const bool busy = state_ == LessonState::Running;
      if (!busy) cv_.wait(lk, [&] { return quit_ || !queue_.empty(); });
      if (quit_) return;
      cmds.swap(queue_);
    }
    const bool had_commands = !cmds.empty();
    for (Command& c : cmds) apply(c);
    if (state_ == LessonState::Running && lesson_) {
      // Paced: wait while the lesson is ahead of the wall clock.
      if (pace_ > 0 && lesson_->simulated_time() > pace_ * wall_) {
        std::unique_lock lk(mu_);
        cv_.wait_for(lk, std::chrono::milliseconds(5), [&] { return quit_ || !queue_.empty(); });
        wall_ += 0.005;  // a pause of the lesson's clock, not of the engine's work
      } else {
        const auto t0 = Clock::now();
        try {
          const int64_t s0 = lesson_->steps();
          lesson_->advance(chunk_);
          const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
          const double steps = static_cast<double>(lesson_->steps() - s0);
          if (dt > 0 && steps > 0) {
            rate_ = rate_ == 0 ? steps / dt : 0.8 * rate_ + 0.2 * steps / dt;
            const double per_step_ms = 1e3 * dt / steps;
            chunk_ = std::clamp<int64_t>(int64_t(kChunkTargetMs / per_step_ms), 1, 20000);
            // Paced: no more than 20 ms of the lesson's time per chunk, for a smooth view.
            const double per_step =
                lesson_->simulated_time() / std::max<int64_t>(1, lesson_->steps());
            if (pace_ > 0 && per_step > 0)
              chunk_ =
                  std::min<int64_t>(chunk_, std::max<int64_t>(1, int64_t(0.02 * pace_ / per_step)));
          }
          if (lesson_->finished()) state_ = LessonState::Finished;
        } catch (const std::exception& e) {
          error_ = e.what();
          state_ = LessonState::Failed;
        }
        wall_ += std::chrono::duration<double>(Clock::now() - t0).count();
      }
    }
    const auto now = Clock::now();
    if (had_commands || state_ != LessonState::Running ||
        std::chrono::duration<double>(now - last_publish).count() >= 1.0 / kPublishHz) {
      publish();
      last_publish = now;
    }
  }
}

}  // namespace triax::studio
