#include "engine/lessons/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace triax {

namespace {
// Edit distance, for "did you mean" on an unknown key or name.
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return row[b.size()];
}
}  // namespace

const LessonParameter* LessonParameters::find(const std::string& key) const {
  for (const LessonParameter& p : p_)
    if (p.key == key) return &p;
  return nullptr;
}

double LessonParameters::get(const std::string& key) const {
  const LessonParameter* p = find(key);
  if (!p) throw LessonError("unknown lesson parameter '" + key + "'");
  return p->value;
}

void LessonParameters::set(const std::string& key, double value) {
  for (LessonParameter& p : p_) {
    if (p.key != key) continue;
    if (!(value >= p.min && value <= p.max) || (p.integer && value != std::floor(value))) {
      std::ostringstream m;
      m << "lesson parameter '" << key << "' = " << value << " is out of range: expected "
        << (p.integer ? "an integer " : "a number ") << "in [" << p.min << ", " << p.max << "]";
      throw LessonError(m.str());
    }
    p.value = value;
    return;
  }
  std::ostringstream m;
  m << "unknown lesson parameter '" << key << "'";
  const LessonParameter* best = nullptr;
  size_t best_d = 1000;
  for (const LessonParameter& p : p_) {
    const size_t d = distance(key, p.key);
    if (d < best_d) best_d = d, best = &p;
  }
  if (best && best_d <= std::max<size_t>(3, key.size() / 2))
    m << " (did you mean '" << best->key << "'?)";
  m << "; this lesson's parameters are:";
  for (const LessonParameter& p : p_) m << " " << p.key;
  throw LessonError(m.str());
}

bool LessonCheck::pass() const {
  if (!std::isfinite(measured)) return false;
  switch (relation) {
    case Relation::Relative:
      return std::abs(measured - expected) <= tolerance * std::abs(expected);
    case Relation::Absolute:
      return std::abs(measured - expected) <= tolerance;
    case Relation::AtLeast:
      return measured >= expected;
  }
  return false;
}

const char* relation_name(LessonCheck::Relation r) {
  switch (r) {
    case LessonCheck::Relation::Relative:
      return "relative";
    case LessonCheck::Relation::Absolute:
      return "absolute";
    case LessonCheck::Relation::AtLeast:
      return "at_least";
  }
  return "?";
}

void Lesson::set_live(const std::string& key, double value) {
  const LessonParameter* p = params_.find(key);
  if (p && !p->live)
    throw LessonError("lesson parameter '" + key + "' cannot change while the lesson runs");
  params_.set(key, value);  // throws for an unknown key or a value out of range
}

std::vector<LessonInfo> lesson_catalog() {
  return {one_contact_lesson_info(), rolling_ball_lesson_info(), incline_lesson_info(),
          sandpile_lesson_info(), triaxial_rolling_lesson_info()};
}

LessonInfo lesson_info(const std::string& name) {
  std::vector<LessonInfo> all = lesson_catalog();
  for (LessonInfo& l : all)
    if (l.name == name) return l;
  std::string m = "unknown lesson '" + name + "'; the lessons are:";
  for (const LessonInfo& l : all) m += " " + l.name;
  throw LessonError(m);
}

std::unique_ptr<Lesson> make_lesson(const std::string& name, const LessonParameters& p) {
  return lesson_info(name).make(p);
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  const size_t n = std::min(x.size(), y.size());
  f.n = static_cast<int>(n);
  if (n < 2) return f;
  double mx = 0, my = 0;
  for (size_t k = 0; k < n; ++k) mx += x[k], my += y[k];
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < n; ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  f.slope = sxx > 0 ? sxy / sxx : 0;
  f.intercept = my - f.slope * mx;
  return f;
}

}  // namespace triax
