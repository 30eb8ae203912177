#include "engine/world.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <thread>
#include <type_traits>

#include "engine/error.hpp"
#include "engine/huge_pages.hpp"
#include "engine/integration_kernel.hpp"
#include "engine/thread_pool.hpp"

namespace triax {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double sphere_mass(double density, double r) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

}  // namespace

World::World(const Material& material, const WallMaterial& wall_material)
    : material_(material), wall_material_(wall_material) {
  law_ = LawParameters::from(material_);
  wall_law_ = LawParameters::for_walls(material_, wall_material_);
  for (auto& w : walls_.w) w.active = false;
}

int World::threads() const {
  if (threads_ > 0) return threads_;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
}

uint32_t World::add_particle(const Vec3& x, double radius) {
  const size_t s = p_.size();
  p_.resize(s + 1);
  const double m = sphere_mass(material_.density, radius);
  p_.x[s] = x;
  p_.x_rebuild[s] = x;
  p_.r[s] = radius;
  p_.inv_m[s] = 1.0 / m;
  p_.inv_i[s] = 1.0 / (0.4 * m * radius * radius);
  const ParticleModuli pm = particle_moduli(material_);
  p_.kn[s] = pm.kn;
  p_.ks[s] = pm.ks;
  moduli_known_ = false;
  const uint32_t id = static_cast<uint32_t>(slot_of_id_.size());
  p_.id[s] = id;
  slot_of_id_.push_back(static_cast<uint32_t>(s));
  need_rebuild_ = true;
  return id;
}

void World::set_skin(double skin) {
  skin_ = skin;
  need_rebuild_ = true;
}

void World::set_material(const Material& m) {
  const bool masses = m.density != material_.density;
  material_ = m;
  law_ = LawParameters::from(material_);
  wall_law_ = LawParameters::for_walls(material_, wall_material_);
  moduli_known_ = false;
  const ParticleModuli pm = particle_moduli(m);
  for (size_t s = 0; s < p_.size(); ++s) {
    p_.kn[s] = pm.kn;
    p_.ks[s] = pm.ks;
    if (masses) {
      const double mass = sphere_mass(m.density, p_.r[s]);
      p_.inv_m[s] = 1.0 / mass;
      p_.inv_i[s] = 1.0 / (0.4 * mass * p_.r[s] * p_.r[s]);
    }
  }
  if (masses) keep_kinematic();
}

void World::scale_radii(double factor) {
  const double f3 = factor * factor * factor;
  double r_max = 0;
  for (size_t s = 0; s < p_.size(); ++s) {
    p_.r[s] *= factor;
    p_.inv_m[s] /= f3;
    p_.inv_i[s] /= f3 * factor * factor;
    r_max = std::max(r_max, p_.r[s]);
  }
  // Growth spends the skin as motion does (a gap shrinks by both radii's growth), so the
  // list stays valid until the two together exceed it: sample generation grows the radii
  // every few steps and would otherwise rebuild as often.
  grown_ += std::max(0.0, r_max * (1 - 1 / factor));
  check_skin();
}

void World::check_skin() {
  const double disp = std::sqrt(max_disp2_) + grown_;
  if (2 * disp > skin_ || disp + wall_move_ > skin_) need_rebuild_ = true;
}

void World::set_radius(uint32_t id, double r) {
  const uint32_t s = slot_of_id_.at(id);
  const double m = sphere_mass(material_.density, r);
  p_.r[s] = r;
  p_.inv_m[s] = 1.0 / m;
  p_.inv_i[s] = 1.0 / (0.4 * m * r * r);
  keep_kinematic();
  need_rebuild_ = true;
}

void World::set_stiffness(uint32_t id, double kn, double ks) {
  const uint32_t s = slot_of_id_.at(id);
  p_.kn[s] = kn;
  p_.ks[s] = ks;  // the pair stiffnesses follow (computed each step from the moduli)
  moduli_known_ = false;
}

void World::set_velocity(uint32_t id, const Vec3& v, const Vec3& w) {
  const uint32_t s = slot_of_id_.at(id);
  p_.v[s] = v;
  p_.w[s] = w;
}

void World::set_position(uint32_t id, const Vec3& x) {
  p_.x[slot_of_id_.at(id)] = x;
  need_rebuild_ = true;
}

void World::set_kinematic(uint32_t id, const Vec3& v, const Vec3& w) {
  if (kinematic_.size() < slot_of_id_.size()) kinematic_.resize(slot_of_id_.size(), 0);
  kinematic_.at(id) = 1;
  keep_kinematic();
  set_velocity(id, v, w);
}

void World::keep_kinematic() {
  for (uint32_t id = 0; id < kinematic_.size(); ++id)
    if (kinematic_[id]) {
      const uint32_t s = slot_of_id_[id];
      p_.inv_m[s] = 0;  // the integration then leaves v and w as they are
      p_.inv_i[s] = 0;
    }
}

ContactKernelArgs World::contact_args() {
  static_assert(sizeof(Vec3) == 3 * sizeof(double) &&
                sizeof(ContactStore::Contribution) == 6 * sizeof(double));
  ContactKernelArgs a;
  a.x = p_.x[0].data();
  a.v = p_.v[0].data();
  a.w = p_.w[0].data();
  a.r = p_.r.data();
  a.pi = c_.i.data();
  a.pj = c_.j.data();
  // One sample, one material is the common case: the kernel then needs no per-particle
  // moduli (two fewer gathers per pair) and computes the same bits from the two scalars.
  if (!moduli_known_) {
    moduli_uniform_ = true;
    for (size_t s = 1; s < p_.size() && moduli_uniform_; ++s)
      moduli_uniform_ = p_.kn[s] == p_.kn[0] && p_.ks[s] == p_.ks[0];
    moduli_known_ = true;
  }
  const bool uniform = moduli_uniform_ && !p_.kn.empty();
  a.kn = uniform ? nullptr : p_.kn.data();
  a.ks = uniform ? nullptr : p_.ks.data();
  a.kn_all = uniform ? p_.kn[0] : 0.0;
  a.ks_all = uniform ? p_.ks[0] : 0.0;
  a.ft = c_.ft.empty() ? nullptr : c_.ft[0].data();
  a.theta = c_.theta.empty() ? nullptr : c_.theta[0].data();
  a.row = c_.row.data();
  a.at_j = c_.at_j.data();
  a.side = c_.side.empty() ? nullptr : c_.side[0].f.data();
  a.fn = c_.fn.data();
  a.flags = c_.flags.data();
  a.tan_mu = law_.tan_mu;
  a.eta = law_.eta;
  a.dt = dt_;
  a.series_factor = law_.series_factor;
  a.beta = law_.beta;
  return a;
}

IntegrationArgs World::integration_args() {
  IntegrationArgs ia;
  ia.x = p_.x[0].data();
  ia.v = p_.v[0].data();
  ia.w = p_.w[0].data();
  static_assert(sizeof(Quat) == 4 * sizeof(double));
  ia.q = p_.q[0].coeffs().data();
  ia.f = p_.f[0].data();
  ia.t = p_.t[0].data();
  ia.x0 = p_.x_rebuild[0].data();
  ia.inv_m = p_.inv_m.data();
  ia.inv_i = p_.inv_i.data();
  ia.r = p_.r.data();
  ia.dt = dt_;
  ia.damping = material_.damping;
  for (int k = 0; k < 3; ++k) ia.g[k] = gravity_[k];
  ia.gravity = !gravity_.isZero();
  return ia;
}

void World::wall_contacts(uint32_t e0, uint32_t e1) {
  const double dt = dt_;
  const Vec3* __restrict x = p_.x.data();
  const Vec3* __restrict v = p_.v.data();
  const Vec3* __restrict w = p_.w.data();
  const double* __restrict r = p_.r.data();
  Vec3* __restrict f_out = p_.f.data();
  Vec3* __restrict t_out = p_.t.data();
  // The wall acts as a sphere of the particle's own stiffness and radius (Hertz-Mindlin:
  // a flat of the grain's material), same sub-models (wall_stiffness).
  // A frictionless wall without rolling resistance (the default) gives a normal force only:
  // the shear and rolling sub-models return zeros, at a tenth of the step's time otherwise.
  const bool normal_only = wall_law_.tan_mu == 0 && wall_law_.beta == 0;
  for (uint32_t e = e0; e < e1; ++e) {
    const uint32_t s = wc_.slot[e];
    const Wall& wall = walls_[wc_.wall[e]];
    const double d = wall.inward() * (x[s][wall.axis] - wall.position);
    const double overlap = r[s] - d;
    if (overlap <= 0) {
      if (wc_.flags[e]) {
        wc_.flags[e] = 0;
        wc_.ft[e].setZero();
        wc_.theta[e].setZero();
        wc_.fn[e] = 0;
      }
      continue;
    }
    ContactKinematics kin;
    kin.n = -wall.inward() * Vec3::Unit(wall.axis);
    kin.overlap = overlap;
    const PairStiffness st = wall_stiffness(wall_law_, p_.kn[s], p_.ks[s], r[s], overlap);
    if (normal_only) {  // what evaluate_contact gives then, bit for bit (ft stays zero)
      const double fn = normal_force(st, overlap);
      wc_.fn[e] = fn;
      wc_.kn[e] = st.kn;
      wc_.flags[e] = kTouching | kSliding;  // at its Coulomb cap, zero
      wc_.ft[e].setZero();
      wc_.theta[e].setZero();
      f_out[s] += -fn * kin.n;
      continue;
    }
    const Vec3 vrel = wall.velocity * Vec3::Unit(wall.axis) - v[s] - d * w[s].cross(kin.n);
    const double vn = vrel.dot(kin.n);
    kin.dus = (vrel - vn * kin.n) * dt;
    kin.dovl = -(vn * dt);
    const Vec3 wrel = -w[s];
    kin.dtheta = (wrel - wrel.dot(kin.n) * kin.n) * dt;
    kin.twist = 0.5 * dt * w[s].dot(kin.n);
    ContactHistory h{wc_.ft[e], wc_.theta[e]};
    const ContactOutcome out = evaluate_contact(wall_law_, st, kin, h);
    wc_.ft[e] = h.ft;
    wc_.theta[e] = h.theta;
    wc_.fn[e] = out.fn;
    wc_.kn[e] = st.kn;
    wc_.flags[e] = static_cast<uint8_t>(kTouching | (out.sliding ? kSliding : 0) |
                                        (out.rolling_plastic ? kRollingPlastic : 0));
    f_out[s] += out.force_on_a;
    t_out[s] += d * kin.n.cross(h.ft) + out.moment_on_a;
  }
}

namespace {

// One thread's chunk of the particle pass (see ContactStore): after each tile of rows,
// the tile's slots that are not deferred take their sums, their wall contacts and their
// leapfrog step; the deferred ones keep their row sum for later.
struct alignas(64) TileContext {  // one thread's; a cache line apart from the others'
  World* world;
  IntegrationKernel integrate;
  const IntegrationArgs* ia;
  ContactStore::Contribution* ring;
  uint64_t mask;
  ContactStore::Contribution* row_sum;   // of the tile, from its first slot
  const uint32_t* deferred;              // the deferred slots from here on ...
  const uint32_t* deferred_end;          // ... to the chunk's end
  ContactStore::Contribution* side_row;  // where deferred[0]'s row sum goes
  std::atomic<int64_t>* progress;        // the end of its last finished tile (a Progress)
  IntegrationResult result;
  Clock::duration in_tiles{};  // time spent here (the rest of the chunk is the force pass)
};

struct alignas(64) Progress {  // a cache line each: every tile stores it
  std::atomic<int64_t> end{0};
};

}  // namespace

void World::finish_tile(void* context, int64_t t0, int64_t t1) {
  TileContext& c = *static_cast<TileContext*>(context);
  const auto start = Clock::now();
  World& w = *c.world;
  Vec3* __restrict f_out = w.p_.f.data();
  Vec3* __restrict t_out = w.p_.t.data();
  // 1. Pair forces in each slot's fixed order: its pairs as j (summed in the ring), then
  //    its row; the ring slot is cleared for the next slot that maps to it.
  const uint32_t* d = c.deferred;
  for (int64_t s = t0; s < t1; ++s) {
    const ContactStore::Contribution& rs = c.row_sum[s - t0];
    if (d != c.deferred_end && *d == s) {
      c.side_row[d - c.deferred] = rs;
      ++d;
      continue;
    }
    ContactStore::Contribution& acc = c.ring[uint64_t(s) & c.mask];
    f_out[s] = acc.f + rs.f;
    t_out[s] = acc.t + rs.t;
    acc.f.setZero();
    acc.t.setZero();
  }
  // 2. Wall contacts and the leapfrog step (integration_kernel.hpp), run by run between
  //    the deferred slots.
  const uint32_t* wstart = w.wc_.start.data();
  int64_t s = t0;
  for (const uint32_t* e = c.deferred; s < t1; ++e) {
    const int64_t stop = e != d ? int64_t(*e) : t1;
    if (stop > s) {
      w.wall_contacts(wstart[s], wstart[stop]);
      const IntegrationResult r = c.integrate(*c.ia, s, stop);
      c.result.max_disp2 = std::max(c.result.max_disp2, r.max_disp2);
      c.result.blown_up = c.result.blown_up || r.blown_up;
    }
    s = stop + 1;
  }
  c.side_row += d - c.deferred;
  c.deferred = d;
  c.progress->store(t1, std::memory_order_release);  // the tile's deferred row sums too
  c.in_tiles += Clock::now() - start;
}

IntegrationResult World::finish_deferred(const uint32_t* ds, const uint32_t* ds_end,
                                         const IntegrationArgs& ia, IntegrationKernel integrate,
                                         const std::atomic<int64_t>* progress) {
  IntegrationResult res;
  if (ds == ds_end) return res;
  const uint32_t* def = c_.deferred.data();
  if (progress) {  // the owner of the slots must have passed the last (and so all) of them
    const int64_t last = def[ds_end[-1]];
    for (int spins = 0; progress->load(std::memory_order_acquire) <= last; ++spins)
      if (spins > 1000) std::this_thread::yield();  // more threads than cores
  }
  // Their entries as j in pair order, then their row.
  for (const uint32_t* e = ds; e != ds_end; ++e) {
    const uint32_t d = *e, s = def[d];
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (uint32_t k = c_.side_start[d]; k < c_.side_start[d + 1]; ++k) {
      f += c_.side[k].f;
      t += c_.side[k].t;
    }
    p_.f[s] = f + c_.side_row[d].f;
    p_.t[s] = t + c_.side_row[d].t;
  }
  // Wall contacts and the step, by runs of consecutive slots.
  for (const uint32_t* e = ds; e != ds_end;) {
    const uint32_t* r = e + 1;
    while (r != ds_end && def[*r] == def[r[-1]] + 1) ++r;
    const uint32_t s0 = def[*e], s1 = def[r[-1]] + 1;
    wall_contacts(wc_.start[s0], wc_.start[s1]);
    const IntegrationResult one = integrate(ia, s0, s1);
    res.max_disp2 = std::max(res.max_disp2, one.max_disp2);
    res.blown_up = res.blown_up || one.blown_up;
    e = r;
  }
  return res;
}

void World::advance_particles() {
  const int64_t n = static_cast<int64_t>(p_.size());
  if (n == 0) return;  // (the arrays below have no first element)
  ThreadPool& pool = pool_.get(threads());
  const int parts = pool.blocks(n, grain_);
  if (c_.plan_parts != parts)  // the thread count (or the span) changed since the rebuild
    c_.plan(static_cast<size_t>(n), parts, max_ring_span_, pool, 16 * grain_);
  const ContactKernelArgs a = contact_args();
  const IntegrationArgs ia = integration_args();
  const ContactKernel kernel = contact_kernel(isa_, law_.law);
  const IntegrationKernel integrate = integration_kernel(isa_);
  // Per-thread scratch: a ring spanning a tile and the farthest pair summed in it.
  const size_t ring = std::bit_ceil(size_t(c_.ring_span) + kTile);
  scratch_.resize(parts);
  for (PassScratch& ps : scratch_) {
    if (ps.ring.size() != ring) ps.ring.assign(ring, {Vec3::Zero(), Vec3::Zero()});
    ps.row_sum.resize(kTile);
  }
  std::array<TileContext, 64> ctx;
  std::array<Clock::duration, 64> in_chunk{};
  std::array<Progress, 64> progress;
  const auto t_pass = Clock::now();
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    const auto start = Clock::now();
    const uint32_t* all = c_.deferred.data();
    const uint32_t* all_end = all + c_.deferred.size();
    const uint32_t* d = std::lower_bound(all, all_end, uint32_t(s0));
    const uint32_t* d_end = std::lower_bound(d, all_end, uint32_t(s1));
    TileContext& c = ctx[b];
    c = TileContext{this,
                    integrate,
                    &ia,
                    scratch_[b].ring.data(),
                    ring - 1,
                    scratch_[b].row_sum.data(),
                    d,
                    d_end,
                    c_.side_row.data() + (d - c_.deferred.data()),
                    &progress[b].end,
                    {},
                    {}};
    ContactKernelSink out;
    out.row_sum = scratch_[b].row_sum[0].f.data();
    out.ring = scratch_[b].ring[0].f.data();
    out.ring_mask = ring - 1;
    out.tile = kTile;
    out.done = &World::finish_tile;
    out.ctx = &c;
    kernel(a, out, s0, s1);
    // The next chunk's slots that wait for this one's pairs (ContactStore::handoff).
    if (b + 1 < parts) {
      const auto t_handoff = Clock::now();
      const uint32_t* h = c_.handoff.data();
      const IntegrationResult r =
          finish_deferred(h + c_.handoff_start[b + 1], h + c_.handoff_start[b + 2], ia, integrate,
                          &progress[b + 1].end);
      c.result.max_disp2 = std::max(c.result.max_disp2, r.max_disp2);
      c.result.blown_up = c.result.blown_up || r.blown_up;
      c.in_tiles += Clock::now() - t_handoff;
    }
    in_chunk[b] = Clock::now() - start;
  });
  const auto t_fixup = Clock::now();
  // The rest of the deferred slots (none below some ten million spheres).
  std::array<IntegrationResult, 64> late{};
  std::atomic<int> late_blocks{0};
  if (!c_.late.empty())
    pool.for_range(
        static_cast<int64_t>(c_.late.size()),
        [&](int64_t l0, int64_t l1) {
          late[late_blocks.fetch_add(1, std::memory_order_relaxed)] =
              finish_deferred(c_.late.data() + l0, c_.late.data() + l1, ia, integrate, nullptr);
        },
        64);
  const auto t_end = Clock::now();
  // The split of the fused pass between forces and the rest, from the threads' clocks.
  double tiles = 0, chunks = 0;
  for (int b = 0; b < parts; ++b) {
    tiles += std::chrono::duration<double>(ctx[b].in_tiles).count();
    chunks += std::chrono::duration<double>(in_chunk[b]).count();
  }
  const double pass = std::chrono::duration<double>(t_fixup - t_pass).count();
  const double share = chunks > 0 ? tiles / chunks : 0.0;
  timings_.forces += pass * (1 - share);
  timings_.integration += pass * share + std::chrono::duration<double>(t_end - t_fixup).count();

  double max_disp2 = 0;
  bool bad = false;
  for (int b = 0; b < parts; ++b) {
    max_disp2 = std::max(max_disp2, ctx[b].result.max_disp2);
    bad = bad || ctx[b].result.blown_up;
  }
  for (int b = 0; b < late_blocks.load(); ++b) {
    max_disp2 = std::max(max_disp2, late[b].max_disp2);
    bad = bad || late[b].blown_up;
  }
  if (bad) {  // name the first culprit (the same one whatever the thread count)
    const double dt = dt_;
    for (int64_t s = 0; s < n; ++s) {
      const double step2 = p_.v[s].squaredNorm() * dt * dt;
      if (!(step2 < 0.25 * p_.r[s] * p_.r[s]) || !(p_.w[s].squaredNorm() * dt * dt < 0.25))
        check_blowup(s, "runaway velocity");
    }
    check_blowup(0, "runaway velocity");
  }
  max_disp2_ = std::max(max_disp2_, max_disp2);
}

void World::sum_wall_forces() {
  for (Wall& wall : walls_.w) {
    wall.force = 0;
    wall.stiffness = 0;
    wall.contacts = 0;
  }
  for (size_t e = 0; e < wc_.size(); ++e) {
    if (!(wc_.flags[e] & kTouching)) continue;
    Wall& wall = walls_[wc_.wall[e]];
    wall.force += wc_.fn[e];
    wall.stiffness += wc_.kn[e];
    ++wall.contacts;
  }
}

void World::check_blowup(int64_t slot, const char* what) const {
  std::ostringstream msg;
  const Vec3 v = p_.v[slot];
  msg << "simulation blew up at step " << step_ << " (t = " << time_ << " s): particle "
      << p_.id[slot] << " (radius " << p_.r[slot] << " m) has " << what << ", |v| = " << v.norm()
      << " m/s at dt = " << dt_ << " s. Hint: the time step is too large for the stiffness "
      << "(critical time step " << critical_time_step()
      << " s); lower dt or the dt safety factor, or check kn and the density.";
  throw SimulationError(msg.str(), step_, p_.id[slot]);
}

void World::step() {
  if (need_rebuild_) rebuild();
  advance_particles();  // times itself: forces and integration
  auto t0 = Clock::now();
  sum_wall_forces();
  wall_move_ = 0;
  for (int k = 0; k < 6; ++k) {
    Wall& wall = walls_[k];
    wall.position += wall.velocity * dt_;
    wall_move_ = std::max(wall_move_, std::abs(wall.position - wall_pos_rebuild_[k]));
  }
  timings_.walls += seconds_since(t0);
  ++step_;
  time_ += dt_;
  check_skin();
}

double World::critical_time_step() const {
  const size_t n = p_.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  // Hertz-Mindlin stiffnesses grow with the overlap (as its square root): a contact counts
  // at twice its current overlap (its force may grow 2^1.5 = 2.8 times before this bound
  // is passed, ~1.4 times its stiffness) and at no less than a reference overlap of
  // kHertzReferenceOverlap R*, which also stands for the one contact of an isolated
  // particle. The owner recomputes the step as the overlaps grow (TriaxialTest every few
  // dozen steps under this law). The linear law's stiffnesses do not depend on the overlap.
  const bool hertz = law_.law == ContactLaw::HertzMindlin;
  auto hertz_overlap = [](double overlap, double r_star) {
    return std::max(2.0 * overlap, kHertzReferenceOverlap * r_star);
  };
  for (size_t k = 0; k < c_.size(); ++k) {
    if (!(c_.flags[k] & kTouching)) continue;
    const uint32_t i = c_.i[k], j = c_.j[k];
    const PairStiffness s =
        hertz ? contact_stiffness(law_, p_.kn[i], p_.kn[j], p_.ks[i], p_.ks[j], p_.r[i], p_.r[j],
                                  hertz_overlap(p_.r[i] + p_.r[j] - (p_.x[j] - p_.x[i]).norm(),
                                                in_series(p_.r[i], p_.r[j])))
              : pair_stiffness(law_, p_.kn[i], p_.kn[j], p_.ks[i], p_.ks[j], p_.r[i], p_.r[j]);
    kt[i] += s.kn;
    kt[j] += s.kn;
    kr[i] += s.ks * p_.r[i] * p_.r[i] + s.kr;
    kr[j] += s.ks * p_.r[j] * p_.r[j] + s.kr;
  }
  for (size_t e = 0; e < wc_.size(); ++e) {
    if (!(wc_.flags[e] & kTouching)) continue;
    const uint32_t s = wc_.slot[e];
    double overlap = 0;
    if (hertz) {
      const Wall& wall = walls_[wc_.wall[e]];
      overlap =
          hertz_overlap(p_.r[s] - wall.inward() * (p_.x[s][wall.axis] - wall.position), p_.r[s]);
    }
    const PairStiffness st = wall_stiffness(wall_law_, p_.kn[s], p_.ks[s], p_.r[s], overlap);
    kt[s] += st.kn;
    kr[s] += st.ks * p_.r[s] * p_.r[s] + st.kr;
  }
  double dt = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < n; ++s) {
    if (kt[s] == 0) {  // isolated: one contact with a like particle
      const PairStiffness st =
          contact_stiffness(law_, p_.kn[s], p_.kn[s], p_.ks[s], p_.ks[s], p_.r[s], p_.r[s],
                            kHertzReferenceOverlap * 0.5 * p_.r[s]);
      kt[s] = st.kn;
      kr[s] = st.ks * p_.r[s] * p_.r[s] + st.kr;
    }
    dt = std::min(dt, std::sqrt(1.0 / (p_.inv_m[s] * kt[s])));
    if (kr[s] > 0) dt = std::min(dt, std::sqrt(1.0 / (p_.inv_i[s] * kr[s])));
  }
  return dt;
}

}  // namespace triax
