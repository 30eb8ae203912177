#include "app/studies/calibration/search/surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "app/studies/calibration/search/design.hpp"
#include "app/studies/calibration/search/residual_model.hpp"

namespace triax::studies::calibration {

namespace {

std::vector<double> snapped(const SurrogateSearch& s, std::vector<double> u) {
  for (size_t d = 0; d < u.size() && d < s.grid.size(); ++d)
    if (s.grid[d] > 0) u[d] = std::clamp(std::round(u[d] / s.grid[d]) * s.grid[d], 0.0, 1.0);
  return u;
}

Eigen::VectorXd vec(const std::vector<double>& u) {
  return Eigen::Map<const Eigen::VectorXd>(u.data(), Eigen::Index(u.size()));
}
std::vector<double> stdvec(const Eigen::VectorXd& u) {
  return {u.data(), u.data() + u.size()};
}

// The trust region at one level, over the candidates measured there.
class TrustRegion {
 public:
  using ModelOf = std::function<ResidualModel(const Eigen::VectorXd& centre, double radius)>;

  TrustRegion(SearchProblem& p, const SurrogateSearch& s, const Level& L, std::string phase,
              std::vector<int> terms, std::mt19937_64& rng)
      : p_(p), s_(s), L_(L), phase_(std::move(phase)), terms_(std::move(terms)), rng_(rng) {}

  // Candidates at this level (ok or not), in the order measured.
  std::vector<Candidate> data;

  double sos(const Candidate& c) const {
    if (!c.ok) return std::numeric_limits<double>::infinity();
    double f = 0;
    for (int t : terms_) f += c.r[t] * c.r[t];
    return f;
  }
  const Candidate* best() const {
    const Candidate* b = nullptr;
    for (const Candidate& c : data)
      if (c.ok && (!b || sos(c) < sos(*b))) b = &c;
    return b;
  }
  std::vector<ResidualSample> samples() const {
    std::vector<ResidualSample> out;
    for (const Candidate& c : data)
      if (c.ok) out.push_back({vec(c.u), c.r});
    return out;
  }

  std::vector<Candidate> evaluate(std::vector<std::vector<double>> us) {
    for (auto& u : us) u = snapped(s_, u);
    std::vector<Candidate> res = p_.evaluate(phase_, L_, us);
    data.insert(data.end(), res.begin(), res.end());
    return res;
  }

  // Up to `budget` candidates from the best one measured here. `model_of` builds the model.
  // `at_tolerance`: stop once every term is within its tolerance (the screen level, whose
  // optimum is only a start for the full one).
  void run(int budget, double delta, double delta_min, bool at_tolerance, const ModelOf& model_of) {
    const int n = int(p_.dimensions());
    int used = 0, stalled = 0;
    RoundClock clock(p_);  // no batch that would end past the budget
    while (used < budget && !p_.out_of_time() && clock.fits_another(phase_ + " batch")) {
      const Candidate* b = best();
      if (!b) return;
      const Candidate centre_c = *b;
      const double f0 = sos(centre_c);
      if (f0 < 1e-4 * double(terms_.size()) || (at_tolerance && centre_c.max_term <= 1)) return;
      const Eigen::VectorXd c = vec(centre_c.u);
      // Weights over about the trust region: far design points steady the fit, but must not
      // bend it where the step is taken.
      const ResidualModel m = model_of(c, std::max(1.5 * delta, 0.1));
      const Eigen::VectorXd lo = (c.array() - delta).cwiseMax(0.0);
      const Eigen::VectorXd hi = (c.array() + delta).cwiseMin(1.0);
      std::vector<Eigen::VectorXd> starts{c};
      for (const Candidate& d : data)
        if (d.ok && d.id != centre_c.id) starts.push_back(vec(d.u));
      std::sort(starts.begin() + 1, starts.end(), [&](const auto& a, const auto& z) {
        return m.sum_of_squares(a) < m.sum_of_squares(z);
      });
      if (starts.size() > 4) starts.resize(4);
      const Eigen::VectorXd step_u = minimise_in_box(m, lo, hi, starts);
      const double predicted = m.sum_of_squares(c) - m.sum_of_squares(step_u);
      const double step = (step_u - c).cwiseAbs().maxCoeff();
      std::vector<std::vector<double>> batch;
      // The model sees nothing to gain here: improve it where it knows least instead.
      const bool model_step = step > 1e-3 && predicted > 0;
      if (model_step) batch.push_back(stdvec(step_u));
      const int want = std::max(1, std::min(s_.batch, budget - used));
      while (int(batch.size()) < want) batch.push_back(space_filling_point(lo, hi, batch));
      used += int(batch.size());
      clock.start();
      const std::vector<Candidate> res = evaluate(batch);
      clock.stop();
      double f1 = std::numeric_limits<double>::infinity();
      for (const Candidate& r : res) f1 = std::min(f1, sos(r));
      const double rho = model_step && std::isfinite(f1) ? (f0 - sos(res.front())) / predicted : -1;
      if (f1 < f0) {
        if (rho > 0.75 && step > 0.9 * delta)
          delta = std::min(2 * delta, 0.5);
        else if (model_step && step < 0.5 * delta)
          delta = std::max(2 * step, 2 * delta_min);  // the optimum is near: model it closely
        stalled = f1 > 0.98 * f0 ? stalled + 1 : 0;
      } else {
        delta *= 0.5;
        ++stalled;
      }
      p_.log()("%s: %d candidates, best %.4g (was %.4g), model ratio %.2f, delta %.3g",
               phase_.c_str(), int(res.size()), f1 / std::max<size_t>(1, terms_.size()),
               f0 / std::max<size_t>(1, terms_.size()), rho, delta);
      if (delta < delta_min || stalled >= 2) return;
      (void)n;
    }
  }

 private:
  // The point of the box farthest from every measured and chosen point (of a seeded draw).
  std::vector<double> space_filling_point(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                          const std::vector<std::vector<double>>& chosen) {
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<double> best;
    double best_gap = -1;
    for (int k = 0; k < 128; ++k) {
      std::vector<double> u(static_cast<size_t>(lo.size()));
      for (Eigen::Index d = 0; d < lo.size(); ++d)
        u[size_t(d)] = lo[d] + unit(rng_) * (hi[d] - lo[d]);
      double gap = std::numeric_limits<double>::infinity();
      auto near = [&](const std::vector<double>& v) {
        double s = 0;
        for (size_t d = 0; d < u.size(); ++d) s += (u[d] - v[d]) * (u[d] - v[d]);
        gap = std::min(gap, s);
      };
      for (const Candidate& c : data) near(c.u);
      for (const auto& v : chosen) near(v);
      if (gap > best_gap) {
        best_gap = gap;
        best = u;
      }
    }
    return best;
  }

  SearchProblem& p_;
  const SurrogateSearch& s_;
  const Level& L_;
  std::string phase_;
  std::vector<int> terms_;
  std::mt19937_64& rng_;
};

}  // namespace

Candidate surrogate_search(SearchProblem& problem, const SurrogateSearch& s, Candidate start) {
  const Objective& obj = problem.objective();
  const int n = int(problem.dimensions());
  const Level& screen = *s.screen;
  const Level& full = *s.full;
  std::mt19937_64 rng(s.seed);
  std::vector<int> terms;
  for (size_t t = 0; t < obj.size(); ++t)
    if (obj.counts(t, s.measures, full.elastic)) terms.push_back(int(t));

  const bool two_levels = screen.name != full.name;
  TrustRegion low(problem, s, screen, "surrogate", terms, rng);
  TrustRegion high(problem, s, full, "surrogate_full", terms, rng);
  for (const Candidate& c : s.history) {
    if (c.level == screen.name) low.data.push_back(c);
    if (two_levels && c.level == full.name) high.data.push_back(c);
  }

  // design: the start and a maximin Latin hypercube, up to design_points on the screen.
  const int want = s.design_points > 0 ? s.design_points : 2 * n + 2;
  int have = 0;
  for (const Candidate& c : low.data) have += c.ok;
  if (have < want && !problem.out_of_time()) {
    problem.enter_phase("design", screen.name);
    std::vector<std::vector<double>> pts;
    bool start_known = false;
    for (const Candidate& c : low.data) start_known = start_known || c.u == start.u;
    if (!start_known) pts.push_back(start.u);
    // Around the start, not over the whole box: the bounds' corners hold the costly tests
    // (kn x20 is a 4.5 times shorter time step) and rarely the answer.
    const double width = std::clamp(2 * s.design_radius, 0.0, 1.0);
    for (auto u : space_filling_design(size_t(want - have - int(pts.size())), size_t(n), s.seed)) {
      for (int d = 0; d < n; ++d) {
        const double lo = std::clamp(start.u[size_t(d)] - width / 2, 0.0, 1.0 - width);
        u[size_t(d)] = lo + u[size_t(d)] * width;
      }
      pts.push_back(u);
    }
    problem.log()("design: %zu space-filling candidates on the %s level (%d measured already)",
                  pts.size(), screen.name.c_str(), have);
    for (auto& u : pts) u = snapped(s, u);
    const std::vector<Candidate> res = problem.evaluate("design", screen, pts);
    low.data.insert(low.data.end(), res.begin(), res.end());
  }

  const auto screen_model = [&](const Eigen::VectorXd& c, double radius) {
    return ResidualModel(low.samples(), terms, c, radius);
  };
  problem.enter_phase("surrogate", screen.name);
  if (two_levels)
    problem.log()("surrogate: the trust region on the %s level, then on the %s level",
                  screen.name.c_str(), full.name.c_str());
  low.run(s.screen_candidates > 0 ? s.screen_candidates : 3 * n + 4, 0.25, 0.02, two_levels,
          screen_model);
  const Candidate* sb = low.best();
  if (!two_levels) return sb ? *sb : start;
  if (!sb) return start;

  // full: the screen optimum, then the trust region on the corrected screen model.
  problem.enter_phase("surrogate_full", full.name);
  if (!high.best() && !problem.out_of_time()) {
    const Candidate f = high.evaluate({sb->u}).front();
    if (!f.ok) {
      problem.log()("surrogate_full: candidate %lld failed on the full sample", (long long)f.id);
      return *sb;
    }
  }
  const auto full_model = [&](const Eigen::VectorXd& c, double radius) {
    ResidualModel m = screen_model(c, radius);
    // The discrepancy: full residual minus the screen model, at every full point.
    std::vector<ResidualSample> d;
    for (const Candidate& f : high.data)
      if (f.ok) {
        ResidualSample rs{vec(f.u), f.r};
        const Eigen::VectorXd mv = m.value(rs.u);
        for (size_t k = 0; k < terms.size(); ++k) rs.r[terms[k]] -= mv[Eigen::Index(k)];
        d.push_back(rs);
      }
    if (!d.empty()) m.add(ResidualModel(d, terms, c, 0.5));
    return m;
  };
  high.run(s.full_candidates > 0 ? s.full_candidates : n + 4, 0.15, 0.02, false, full_model);
  const Candidate* fb = high.best();
  return fb ? *fb : *sb;
}

}  // namespace triax::studies::calibration
