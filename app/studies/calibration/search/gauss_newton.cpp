#include "app/studies/calibration/search/gauss_newton.hpp"

#include <algorithm>
#include <cmath>

namespace triax::studies::calibration {

Candidate gauss_newton(SearchProblem& problem, const GaussNewtonStep& step, Candidate cur) {
  const Objective& obj = problem.objective();
  const Level& L = *step.level;
  const std::vector<int>& P = step.params;
  const std::vector<Measure>& M = step.measures;
  const Eigen::VectorXd* shift = step.shift;
  Eigen::MatrixXd* jac = step.jacobian;
  const int n = static_cast<int>(problem.dimensions());
  const size_t terms = obj.size();
  const double h = kDifferenceStep;
  auto active = [&](size_t s, const Eigen::VectorXd& r) {
    return obj.counts(s, M, L.elastic) && std::isfinite(r[s]);
  };
  // The residuals the step minimises: the level's own, or corrected by `shift`.
  // (A candidate evaluated at another level, its sample out of this one's reach, is that
  // level's own: no correction.)
  auto R = [&](const Candidate& c) -> Eigen::VectorXd {
    return shift && c.level == L.name ? c.r + *shift : c.r;
  };
  auto F = [&](const Candidate& c) { return c.ok ? obj.value(R(c), M, L.elastic, nullptr) : kInf; };
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(terms, n);
  const bool have_jac =
      jac && jac->rows() == Eigen::Index(terms) && jac->cols() == n && jac->cwiseAbs().sum() > 0;
  const bool cur_here = cur.id >= 0 && cur.level == L.name;
  if (problem.out_of_time()) return cur;
  if (have_jac && cur_here) {
    J = *jac;
  } else {
    std::vector<std::vector<double>> batch;
    if (!cur_here) batch.push_back(cur.u);
    std::vector<double> du(n, 0);
    if (!have_jac)
      for (int p : P) {
        std::vector<double> u = cur.u;
        du[p] = u[p] + h <= 1 ? h : -h;
        u[p] += du[p];
        batch.push_back(u);
      }
    std::vector<Candidate> res = problem.evaluate(step.phase, L, batch);
    if (!cur_here) {
      cur = res.front();
      res.erase(res.begin());
    }
    if (!cur.ok) {
      problem.log()("%s: the start failed at the %s level; phase skipped", step.phase.c_str(),
                    L.name.c_str());
      return cur;
    }
    if (have_jac) {
      J = *jac;
    } else {
      for (size_t k = 0; k < P.size(); ++k) {
        const int p = P[k];
        // A perturbation evaluated at another level (its sample out of this one's reach)
        // measures another sample: no difference quotient across levels.
        if (!res[k].ok || res[k].level != cur.level) continue;
        for (size_t s = 0; s < terms; ++s)
          if (active(s, cur.r) && std::isfinite(res[k].r[s]))
            J(s, p) = (res[k].r[s] - cur.r[s]) / du[p];
      }
      // A perturbation may already be better than the start.
      for (const Candidate& c : res)
        if (c.ok && F(c) < F(cur)) cur = c;
    }
  }
  double lambda = 1e-3, trust = 0.2;
  for (int it = 0; it < step.max_iterations && !problem.out_of_time(); ++it) {
    const double f0 = F(cur);
    if (f0 < 1e-4) break;  // terms at 1 % of their tolerance: nothing left to gain
    std::vector<int> rows;
    for (size_t s = 0; s < terms; ++s)
      if (active(s, cur.r)) rows.push_back(int(s));
    Eigen::MatrixXd Jp(rows.size(), P.size());
    Eigen::VectorXd r(rows.size());
    const Eigen::VectorXd rc = R(cur);
    for (size_t a = 0; a < rows.size(); ++a) {
      r[a] = rc[rows[a]];
      for (size_t b = 0; b < P.size(); ++b) Jp(a, b) = J(rows[a], P[b]);
    }
    Eigen::MatrixXd A = Jp.transpose() * Jp;
    const Eigen::VectorXd g = Jp.transpose() * r;
    for (Eigen::Index d = 0; d < A.rows(); ++d) A(d, d) += lambda * A(d, d) + 1e-9;
    Eigen::VectorXd du = -A.ldlt().solve(g);
    if (!du.allFinite()) break;
    const double big = du.cwiseAbs().maxCoeff();
    if (big > trust) du *= trust / big;
    std::vector<double> u = cur.u;
    for (size_t b = 0; b < P.size(); ++b) {
      const int p = P[b];
      double lo = 0, hi = 1;
      if (step.centre) {
        lo = std::max(lo, (*step.centre)[p] - step.radius);
        hi = std::min(hi, (*step.centre)[p] + step.radius);
      }
      u[p] = std::clamp(u[p] + du[b], lo, hi);
    }
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    for (int p : P) d[p] = u[p] - cur.u[p];
    if (d.cwiseAbs().maxCoeff() < 2e-4) break;  // at a bound, or converged in u
    Candidate next = problem.evaluate(step.phase, L, {u}).front();
    if (next.ok && next.level == cur.level) {
      // Broyden: J += (dr - J d) d^T / (d^T d), on the rows both candidates measured.
      const Eigen::VectorXd Jd = J * d;
      for (size_t s = 0; s < terms; ++s)
        if (active(s, cur.r) && std::isfinite(next.r[s]))
          J.row(s) += (next.r[s] - cur.r[s] - Jd[s]) / d.squaredNorm() * d.transpose();
    }
    const double f1 = F(next);
    if (f1 < f0) {
      cur = next;
      lambda = std::max(lambda / 3, 1e-6);
      if (f1 > 0.98 * f0 && it > 0) break;  // no longer worth a DEM run per step
    } else {
      lambda *= 8;
      trust *= 0.5;
      if (trust < 0.01) break;
    }
  }
  if (jac) *jac = J;
  return cur;
}

}  // namespace triax::studies::calibration
