// The lesson thread: owns the running Lesson (engine/lesson.hpp) and steps it in its own
// std::thread, like SimulationThread does the triaxial test. The GUI sends commands through
// a queue drained at step boundaries and copies out what the thread publishes under a short
// lock: an immutable view (status, snapshot, plot, checks) rebuilt between chunks. A lesson
// may be paced: at most `pace` simulated seconds per wall-clock second, so that a ball
// rolling for two seconds rolls for two seconds on the screen. Nothing here calls ImGui/GL.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/lessons/lesson.hpp"
#include "engine/snapshot.hpp"

namespace triax::studio {

enum class LessonState { Idle, Running, Paused, Finished, Failed };
const char* lesson_state_name(LessonState s);

// One publication; shared, never modified after it is published.
struct LessonView {
  uint64_t run_id = 0;  // changes on every start
  std::string name;
  LessonState state = LessonState::Idle;
  double fraction = 0, simulated_seconds = 0, wall_seconds = 0, steps_per_second = 0;
  int64_t steps = 0;
  std::vector<std::string> status;
  std::shared_ptr<const Snapshot> snapshot;
  std::shared_ptr<const LessonScene> scene;  // what the 3D view draws over the spheres
  std::shared_ptr<const LessonPlot> plot;
  std::vector<LessonPlot> extra_plots;
  std::vector<LessonCheck> checks;  // once finished
  LessonParameters parameters;      // as applied (live changes included)
  std::string error;
};

class LessonThread {
 public:
  LessonThread();
  ~LessonThread();  // stops the lesson at a step boundary and joins
  LessonThread(const LessonThread&) = delete;
  LessonThread& operator=(const LessonThread&) = delete;

  // pace: simulated seconds per wall second (0: as fast as it goes).
  void start(const LessonInfo& info, const LessonParameters& p, double pace);
  void pause();
  void resume();
  void stop();                                      // back to Idle, the lesson dropped
  void set_live(const std::string& key, double v);  // a live slider (errors in the view)
  std::shared_ptr<const LessonView> view() const;   // short lock, no engine access

 private:
  struct Command {
    enum class Kind { Start, Pause, Resume, Stop, SetLive } kind;
    LessonInfo info;
    LessonParameters params;
    double pace = 0;
    std::string key;
    double value = 0;
  };
  void send(Command c);
  void loop();
  void apply(Command& c);
  void publish();

  // Lesson side: touched only by the lesson thread.
  std::unique_ptr<Lesson> lesson_;
  std::string name_;
  LessonState state_ = LessonState::Idle;
  uint64_t run_id_ = 0;
  double pace_ = 0, wall_ = 0, rate_ = 0;
  int64_t chunk_ = 100;
  std::string error_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Command> queue_;
  bool quit_ = false;
  std::shared_ptr<const LessonView> view_;
  std::thread thread_;  // last: starts after everything above is built
};

}  // namespace triax::studio
