// World::save_state / load_state (world.hpp): the complete dynamic state as named arrays.
// What the next step reads is all here, so a loaded world steps on bitwise as the saved
// one would have: the slot order and the Verlet list as they are (a rebuild at load time
// would give other pairs and another summation order), the positions at the last rebuild
// and the skin spent since (when the next rebuild comes), the forces of the last step
// (the unbalanced-force ratio the test driver reads), the wall contacts with their
// history. What the step recomputes (the particle pass's plan for the thread count,
// per-thread rings, the uniform-moduli flag) is not stored.
#include <algorithm>
#include <cmath>

#include "engine/material_state.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {

std::string join(const std::string& prefix, const char* name) {
  return prefix + "/" + name;
}

[[noreturn]] void bad(const std::string& what) {
  throw StateError("inconsistent state: " + what);
}

}  // namespace

void World::save_state(StateWriter& out, const std::string& prefix) const {
  auto at = [&](const char* name) { return join(prefix, name); };
  const Material& m = material_;
  put_array(out, at("material"), material_state(m));
  put_value(out, at("material_stiffness_reading"), int64_t(m.stiffness_reading));
  put_value(out, at("material_contact_law"), int64_t(m.contact_law));
  put_array(out, at("material_hertz"), std::vector<double>{m.young, m.poisson});
  put_value(out, at("wall_material_mu_deg"), wall_material_.mu_deg);
  put_value(out, at("wall_material_rolling"), uint8_t(wall_material_.rolling ? 1 : 0));

  put_array(out, at("particles/x"), p_.x);
  put_array(out, at("particles/v"), p_.v);
  put_array(out, at("particles/w"), p_.w);
  put_array(out, at("particles/f"), p_.f);
  put_array(out, at("particles/t"), p_.t);
  put_array(out, at("particles/q"), p_.q);
  put_array(out, at("particles/r"), p_.r);
  put_array(out, at("particles/inv_m"), p_.inv_m);
  put_array(out, at("particles/inv_i"), p_.inv_i);
  put_array(out, at("particles/kn"), p_.kn);
  put_array(out, at("particles/ks"), p_.ks);
  put_array(out, at("particles/id"), p_.id);
  put_array(out, at("particles/x_rebuild"), p_.x_rebuild);
  put_array(out, at("slot_of_id"), slot_of_id_);
  put_array(out, at("kinematic"), kinematic_);  // by id; empty while there is none

  put_array(out, at("contacts/i"), c_.i);
  put_array(out, at("contacts/j"), c_.j);
  put_array(out, at("contacts/ft"), c_.ft);
  put_array(out, at("contacts/theta"), c_.theta);
  put_array(out, at("contacts/fn"), c_.fn);
  put_array(out, at("contacts/flags"), c_.flags);
  put_array(out, at("contacts/row"), c_.row);

  put_array(out, at("wall_contacts/slot"), wc_.slot);
  put_array(out, at("wall_contacts/wall"), wc_.wall);
  put_array(out, at("wall_contacts/ft"), wc_.ft);
  put_array(out, at("wall_contacts/theta"), wc_.theta);
  put_array(out, at("wall_contacts/fn"), wc_.fn);
  put_array(out, at("wall_contacts/kn"), wc_.kn);
  put_array(out, at("wall_contacts/flags"), wc_.flags);
  put_array(out, at("wall_contacts/start"), wc_.start);

  std::vector<uint8_t> active(6);
  std::vector<double> position(6), velocity(6), force(6), stiffness(6);
  std::vector<int64_t> contacts(6);
  for (int k = 0; k < 6; ++k) {
    const Wall& w = walls_[k];
    active[k] = w.active ? 1 : 0;
    position[k] = w.position;
    velocity[k] = w.velocity;
    force[k] = w.force;
    stiffness[k] = w.stiffness;
    contacts[k] = w.contacts;
  }
  put_array(out, at("walls/active"), active);
  put_array(out, at("walls/position"), position);
  put_array(out, at("walls/velocity"), velocity);
  put_array(out, at("walls/force"), force);
  put_array(out, at("walls/stiffness"), stiffness);
  put_array(out, at("walls/contacts"), contacts);
  put_array(out, at("walls/position_at_rebuild"),
            std::vector<double>(wall_pos_rebuild_.begin(), wall_pos_rebuild_.end()));

  put_value(out, at("gravity"), gravity_);
  put_value(out, at("dt"), dt_);
  put_value(out, at("skin"), skin_);
  put_value(out, at("step"), step_);
  put_value(out, at("time"), time_);
  put_value(out, at("need_rebuild"), uint8_t(need_rebuild_ ? 1 : 0));
  put_value(out, at("max_disp2"), max_disp2_);
  put_value(out, at("grown"), grown_);
  put_value(out, at("wall_move"), wall_move_);
}

void World::load_state(const StateReader& in, const std::string& prefix) {
  auto at = [&](const char* name) { return join(prefix, name); };
  // Read into a fresh world first: a state that fails its checks leaves this one intact.
  World w(*this);
  std::vector<double> mat;
  get_array(in, at("material"), mat, kMaterialStateDoubles);
  Material m = material_;  // fields a later engine adds keep the constructed values
  set_material_state(m, mat);
  const int64_t reading = get_value<int64_t>(in, at("material_stiffness_reading"));
  if (reading != int64_t(StiffnessReading::Paper) && reading != int64_t(StiffnessReading::Full))
    bad("material_stiffness_reading " + std::to_string(reading));
  m.stiffness_reading = static_cast<StiffnessReading>(reading);
  const int64_t law = get_value<int64_t>(in, at("material_contact_law"));
  if (law != int64_t(ContactLaw::Linear) && law != int64_t(ContactLaw::HertzMindlin))
    bad("material_contact_law " + std::to_string(law));
  m.contact_law = static_cast<ContactLaw>(law);
  std::vector<double> hertz;
  get_array(in, at("material_hertz"), hertz, 2);
  m.young = hertz[0];
  m.poisson = hertz[1];
  w.material_ = m;
  w.wall_material_.mu_deg = get_value<double>(in, at("wall_material_mu_deg"));
  w.wall_material_.rolling = get_value<uint8_t>(in, at("wall_material_rolling")) != 0;
  w.law_ = LawParameters::from(w.material_);
  w.wall_law_ = LawParameters::for_walls(w.material_, w.wall_material_);

  Particles& p = w.p_;
  get_array(in, at("particles/x"), p.x);
  const size_t n = p.x.size();
  get_array(in, at("particles/v"), p.v, n);
  get_array(in, at("particles/w"), p.w, n);
  get_array(in, at("particles/f"), p.f, n);
  get_array(in, at("particles/t"), p.t, n);
  get_array(in, at("particles/q"), p.q, n);
  get_array(in, at("particles/r"), p.r, n);
  get_array(in, at("particles/inv_m"), p.inv_m, n);
  get_array(in, at("particles/inv_i"), p.inv_i, n);
  get_array(in, at("particles/kn"), p.kn, n);
  get_array(in, at("particles/ks"), p.ks, n);
  get_array(in, at("particles/id"), p.id, n);
  get_array(in, at("particles/x_rebuild"), p.x_rebuild, n);
  get_array(in, at("slot_of_id"), w.slot_of_id_, n);
  get_array(in, at("kinematic"), w.kinematic_);
  if (!w.kinematic_.empty() && w.kinematic_.size() != n)
    bad("kinematic has " + std::to_string(w.kinematic_.size()) + " entries");
  if (n >= (size_t(1) << 32) - 1) bad("too many particles");
  for (size_t s = 0; s < n; ++s) {
    if (p.id[s] >= n || w.slot_of_id_[p.id[s]] != s) bad("particles/id and slot_of_id disagree");
    if (!(p.r[s] > 0))
      bad("particle " + std::to_string(p.id[s]) + " has radius " + std::to_string(p.r[s]));
  }

  ContactStore& c = w.c_;
  get_array(in, at("contacts/i"), c.i);
  const size_t np = c.i.size();
  get_array(in, at("contacts/j"), c.j, np);
  get_array(in, at("contacts/ft"), c.ft, np);
  get_array(in, at("contacts/theta"), c.theta, np);
  get_array(in, at("contacts/fn"), c.fn, np);
  get_array(in, at("contacts/flags"), c.flags, np);
  get_array(in, at("contacts/row"), c.row);
  // The step walks the list by rows: pairs sorted by (i, j), i < j < n, rows matching.
  for (size_t k = 0; k < np; ++k) {
    if (!(c.i[k] < c.j[k] && c.j[k] < n))
      bad("contact pair " + std::to_string(k) + " out of range");
    if (k > 0 && !(c.i[k - 1] < c.i[k] || (c.i[k - 1] == c.i[k] && c.j[k - 1] < c.j[k])))
      bad("contact pairs not sorted at " + std::to_string(k));
  }
  if (!c.row.empty() || n > 0) {
    if (c.row.size() != n + 1) bad("contacts/row has " + std::to_string(c.row.size()) + " entries");
    for (size_t s = 0; s < n; ++s) {
      const uint32_t b = c.row[s], e = c.row[s + 1];
      if (b > e || e > np) bad("contacts/row not ascending at " + std::to_string(s));
      for (uint32_t k = b; k < e; ++k)
        if (c.i[k] != s) bad("contacts/row does not match the pairs at slot " + std::to_string(s));
    }
    if (c.row[0] != 0 || c.row[n] != np) bad("contacts/row does not span the pairs");
  }

  WallContacts& wc = w.wc_;
  get_array(in, at("wall_contacts/slot"), wc.slot);
  const size_t nw = wc.slot.size();
  get_array(in, at("wall_contacts/wall"), wc.wall, nw);
  get_array(in, at("wall_contacts/ft"), wc.ft, nw);
  get_array(in, at("wall_contacts/theta"), wc.theta, nw);
  get_array(in, at("wall_contacts/fn"), wc.fn, nw);
  get_array(in, at("wall_contacts/kn"), wc.kn, nw);
  get_array(in, at("wall_contacts/flags"), wc.flags, nw);
  get_array(in, at("wall_contacts/start"), wc.start);
  if (!wc.start.empty() || n > 0) {
    if (wc.start.size() != n + 1) bad("wall_contacts/start has the wrong length");
    if (wc.start[0] != 0 || wc.start[n] != nw) bad("wall_contacts/start does not span the entries");
    for (size_t s = 0; s < n; ++s) {
      if (wc.start[s] > wc.start[s + 1]) bad("wall_contacts/start not ascending");
      for (uint32_t e = wc.start[s]; e < wc.start[s + 1]; ++e)
        if (wc.slot[e] != s || wc.wall[e] >= 6) bad("wall contact " + std::to_string(e));
    }
  }

  std::vector<uint8_t> active;
  std::vector<double> position, velocity, force, stiffness, at_rebuild;
  std::vector<int64_t> contacts;
  get_array(in, at("walls/active"), active, 6);
  get_array(in, at("walls/position"), position, 6);
  get_array(in, at("walls/velocity"), velocity, 6);
  get_array(in, at("walls/force"), force, 6);
  get_array(in, at("walls/stiffness"), stiffness, 6);
  get_array(in, at("walls/contacts"), contacts, 6);
  get_array(in, at("walls/position_at_rebuild"), at_rebuild, 6);
  for (int k = 0; k < 6; ++k) {
    Wall& wall = w.walls_[k];
    wall.active = active[k] != 0;
    wall.position = position[k];
    wall.velocity = velocity[k];
    wall.force = force[k];
    wall.stiffness = stiffness[k];
    wall.contacts = contacts[k];
    w.wall_pos_rebuild_[k] = at_rebuild[k];
  }

  w.gravity_ = get_value<Vec3>(in, at("gravity"));
  w.dt_ = get_value<double>(in, at("dt"));
  w.skin_ = get_value<double>(in, at("skin"));
  w.step_ = get_value<int64_t>(in, at("step"));
  w.time_ = get_value<double>(in, at("time"));
  w.need_rebuild_ = get_value<uint8_t>(in, at("need_rebuild")) != 0;
  w.max_disp2_ = get_value<double>(in, at("max_disp2"));
  w.grown_ = get_value<double>(in, at("grown"));
  w.wall_move_ = get_value<double>(in, at("wall_move"));
  if (!(w.dt_ > 0) || !std::isfinite(w.dt_)) bad("time step " + std::to_string(w.dt_));

  // Recomputed by the next step: the pass's plan and rings, the uniform-moduli flag.
  w.c_.plan_parts = 0;
  w.scratch_.clear();
  w.moduli_known_ = false;
  // This world's own settings stay (thread count, ISA, grain, ring span).
  w.threads_ = threads_;
  w.isa_ = isa_;
  w.grain_ = grain_;
  w.max_ring_span_ = max_ring_span_;
  *this = std::move(w);
}

}  // namespace triax
