#include "app/studies/sample_cache.hpp"

#include <chrono>

#include "app/formats/config_file.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

namespace triax::studies {

std::string sample_key(const TriaxConfig& cfg) {
  if (!cfg.sample.packing_file.empty()) return {};
  // Everything generation reads, nothing else: the rest set to defaults.
  TriaxConfig k;
  k.sample = cfg.sample;
  k.material = cfg.material;
  k.material.mu_deg = Material{}.mu_deg;
  k.material.beta = Material{}.beta;
  k.test.dt = cfg.test.dt;
  k.test.dt_safety = cfg.test.dt_safety;
  return to_toml(k);
}

std::shared_ptr<const World> prepare_sample(const TriaxConfig& cfg, const std::atomic<bool>* stop) {
  TriaxialTest test(cfg);
  std::shared_ptr<World> world;
  TestEvents ev;
  ev.on_sample_ready = [&]() { world = std::make_shared<World>(test.world()); };
  test.set_events(ev);
  while (!world && test.stage() == Stage::Generation) {
    if (stop && stop->load()) return nullptr;
    test.advance(500);
  }
  return world;
}

bool SampleCache::has(const std::string& key) const {
  std::lock_guard lock(mu_);
  for (const auto& e : entries_)
    if (e->key == key) return true;
  return false;
}

bool SampleCache::ready(const std::string& key) const {
  std::lock_guard lock(mu_);
  for (const auto& e : entries_)
    if (e->key == key) return e->ready && e->world;
  return false;
}

std::shared_ptr<const World> SampleCache::get(const TriaxConfig& cfg, const std::atomic<bool>* stop,
                                              double* prepare_seconds) {
  if (prepare_seconds) *prepare_seconds = 0;
  const std::string key = sample_key(cfg);
  if (key.empty()) return nullptr;
  std::shared_ptr<Entry> entry;
  {
    std::unique_lock lock(mu_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if ((*it)->key != key) continue;
      entry = *it;
      entries_.splice(entries_.begin(), entries_, it);
      break;
    }
    if (entry) {
      cv_.wait(lock, [&] { return entry->ready; });
      if (entry->error) std::rethrow_exception(entry->error);
      if (entry->world) return entry->world;
      // The preparer was stopped: prepare it ourselves below.
      entries_.remove(entry);
    }
    entry = std::make_shared<Entry>();
    entry->key = key;
    entries_.push_front(entry);
    // Evict the least recently used ready entries beyond capacity.
    while (entries_.size() > capacity_ && entries_.back()->ready) entries_.pop_back();
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<const World> world;
  std::exception_ptr error;
  try {
    world = prepare_sample(cfg, stop);
  } catch (...) {
    error = std::current_exception();
  }
  if (prepare_seconds)
    *prepare_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    std::lock_guard lock(mu_);
    entry->world = world;
    entry->error = error;
    entry->ready = true;
    if (!world && !error) entries_.remove(entry);
  }
  cv_.notify_all();
  if (error) std::rethrow_exception(error);
  return world;
}

}  // namespace triax::studies
