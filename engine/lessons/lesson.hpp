// Lessons: small scenes that show rolling resistance, each run over the same World and the
// same composed contact law as the triaxial test (no special physics), each with its closed
// form and the checks that hold the run to it. A lesson is a driver like TriaxialTest: the
// caller steps it in chunks with advance() and, between chunks, reads its snapshot, its
// curve and its plot, or changes a live parameter. Nothing here does I/O.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/lessons/lesson_scene.hpp"
#include "engine/snapshot.hpp"

namespace triax {

// A bad lesson name or parameter: the message names the key, the value and the range.
class LessonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LessonParameter {
  std::string key;   // "beta", "tilt_deg", ...: the unit is in the name where it has one
  double value = 0;  // SI or the unit in the key's name
  double min = 0, max = 0;
  std::string help;
  bool live = false;     // may change while the lesson runs (a studio slider)
  bool integer = false;  // counts (particles, cycles)
};

class LessonParameters {
 public:
  LessonParameters() = default;
  explicit LessonParameters(std::vector<LessonParameter> p) : p_(std::move(p)) {}
  double get(const std::string& key) const;
  // Throws LessonError naming the key (with the nearest known one) or the value and range.
  void set(const std::string& key, double value);
  const LessonParameter* find(const std::string& key) const;
  const std::vector<LessonParameter>& all() const { return p_; }

 private:
  std::vector<LessonParameter> p_;
};

// One comparison of the run with its closed form.
struct LessonCheck {
  enum class Relation {
    Relative,  // |measured - expected| <= tolerance |expected|
    Absolute,  // |measured - expected| <= tolerance
    AtLeast,   // measured >= expected (tolerance unused, 0)
  };
  std::string name;
  double measured = 0, expected = 0, tolerance = 0;
  Relation relation = Relation::Relative;
  std::string unit;  // of measured and expected
  std::string note;  // where the expected value comes from
  bool pass() const;
};
const char* relation_name(LessonCheck::Relation r);

// The lesson's curve, one row per record (written as CSV).
struct LessonTable {
  std::vector<std::string> columns;  // names with their unit, e.g. "t_s", "v_m_per_s"
  std::vector<std::vector<double>> rows;
};

struct LessonLine {
  std::string label;
  std::vector<double> x, y;
  bool analytic = false;  // the closed form, drawn over the measured lines
};

struct LessonPlot {
  std::string title, x_label, y_label;
  std::vector<LessonLine> lines;
};

class Lesson {
 public:
  virtual ~Lesson() = default;
  virtual std::string name() const = 0;
  // Runs up to max_steps engine steps. Returns false once the lesson has finished.
  virtual bool advance(int64_t max_steps) = 0;
  virtual bool finished() const = 0;
  virtual double fraction_done() const = 0;  // 0..1, for progress
  virtual Snapshot snapshot() const = 0;
  virtual LessonTable table() const = 0;
  virtual LessonPlot plot() const = 0;
  // More plots of the same run, shown under the first (none by default).
  virtual std::vector<LessonPlot> extra_plots() const { return {}; }
  // The checks against the closed forms; meaningful once finished().
  virtual std::vector<LessonCheck> checks() const = 0;
  // A few lines for a HUD or a status line: what the scene shows now.
  virtual std::vector<std::string> status_lines() const = 0;
  // What the picture shows besides the snapshot's spheres at this step: the board, gravity,
  // forces and moments with their values, a label per body, paths, fits, the framing box.
  virtual LessonScene scene() const = 0;
  // The pictures a movie shows side by side, in step (one by default: snapshot(), scene()).
  struct View {
    Snapshot snapshot;
    LessonScene scene;
  };
  virtual std::vector<View> views() const { return {{snapshot(), scene()}}; }
  // Changes a live parameter from the next step on (a slider). Throws LessonError.
  virtual void set_live(const std::string& key, double value);
  virtual double simulated_time() const = 0;  // s
  virtual int64_t steps() const = 0;
  const LessonParameters& parameters() const { return params_; }

 protected:
  explicit Lesson(LessonParameters p) : params_(std::move(p)) {}
  LessonParameters params_;
};

struct LessonInfo {
  std::string name;        // "one-contact", ...
  std::string title;       // one line
  std::string summary;     // what it shows and checks, a sentence or two
  std::string color_mode;  // how the 3D view colours it: "rolling", "rotation", ...
  LessonParameters defaults;
  std::function<std::unique_ptr<Lesson>(const LessonParameters&)> make;
};

// The five lessons, in teaching order.
std::vector<LessonInfo> lesson_catalog();
// Throws LessonError for an unknown name (the message lists the names).
LessonInfo lesson_info(const std::string& name);
std::unique_ptr<Lesson> make_lesson(const std::string& name, const LessonParameters& p);

// Drivers (one file each).
LessonInfo one_contact_lesson_info();
LessonInfo rolling_ball_lesson_info();
LessonInfo incline_lesson_info();
LessonInfo sandpile_lesson_info();
LessonInfo triaxial_rolling_lesson_info();

// Helpers for the drivers.
struct LineFit {
  double slope = 0, intercept = 0;
  int n = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace triax
