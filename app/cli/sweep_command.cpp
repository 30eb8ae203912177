// `triax sweep`: many tests from a table, on the evaluation farm (app/studies): J at once
// here, or under mpirun; resumable; one row per job for schedulers (--task-index), merged
// afterwards (--merge).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/cli/checkpoint_options.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/cli/interrupt_flag.hpp"
#include "app/session/run_directory.hpp"
#include "app/studies/farm.hpp"
#include "app/studies/job_record.hpp"
#include "app/studies/sweep_report.hpp"
#include "app/studies/sweep_table.hpp"

namespace triax {

namespace {
namespace fs = std::filesystem;
using namespace triax::studies;

struct SweepOptions {
  ConfigOptions config;
  std::string table;
  std::string out;
  std::string merge;
  int jobs = 1;
  int task_index = -1;
  bool force = false;
  bool quiet = false;
  std::string checkpoint_every;
};

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

void print_table(const SweepReport& rep) {
  std::printf("%5s %-9s %10s %8s %9s %9s %11s %9s %8s\n", "row", "status", "E_MPa", "nu", "phi_deg",
              "psi_deg", "q_peak_kPa", "eps1_pk%", "wall_s");
  for (const SweepLine& l : rep.lines) {
    const MacroParameters& m = l.summary.macro;
    std::printf("%5d %-9s %10.2f %8.3f %9.2f %9.2f %11.1f %9.2f %8.1f", l.index,
                job_status_name(l.status), m.young_modulus / 1e6, m.poisson_ratio,
                m.peak_friction_deg, m.dilatancy_deg, m.peak_deviator / 1e3,
                100 * m.axial_strain_at_peak, l.wall_seconds);
    if (!l.error.empty()) std::printf("  %s", l.error.c_str());
    std::printf("\n");
  }
  std::map<int, double> env;
  for (const SweepLine& l : rep.lines)
    if (std::isfinite(l.envelope_phi_deg)) env[l.group] = l.envelope_phi_deg;
  for (const auto& [g, phi] : env)
    std::printf("series group of row %d: envelope through the origin phi = %.2f deg\n", g, phi);
}

int count(const SweepReport& rep, JobStatus s) {
  int n = 0;
  for (const SweepLine& l : rep.lines) n += l.status == s;
  return n;
}

int merge(const std::string& dir, bool quiet) {
  SweepManifest m;
  try {
    m = read_manifest(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  }
  const SweepReport rep = collect_report(dir, m);
  try {
    write_report(dir, rep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 1;
  }
  if (!quiet) print_table(rep);
  const int pending = count(rep, JobStatus::Pending), failed = count(rep, JobStatus::Failed);
  std::printf("merged %zu rows of %s: %d done, %d failed, %d pending -> sweep.csv, sweep.h5\n",
              rep.lines.size(), dir.c_str(), count(rep, JobStatus::Done), failed, pending);
  return pending > 0 ? 3 : failed > 0 ? 1 : 0;
}

// Rate-limited progress on stderr: rows done / running / failed, ETA.
class SweepProgress {
 public:
  SweepProgress(size_t total, size_t skipped, int workers, bool quiet)
      : total_(total), skipped_(skipped), workers_(workers), quiet_(quiet) {}
  void started() { ++running_; }
  void finished(const FarmResult& r, const std::string& label) {
    --running_;
    if (r.status == JobStatus::Done) {
      ++done_;
      work_ += r.wall_seconds;
      ++timed_;
    } else if (r.status == JobStatus::Failed) {
      ++failed_;
    }
    if (quiet_) return;
    const MacroParameters& m = r.summary.macro;
    if (r.resumed_from_step >= 0)
      std::fprintf(stderr, "sweep: %s resumed from its checkpoint at step %lld\n", label.c_str(),
                   static_cast<long long>(r.resumed_from_step));
    if (r.status == JobStatus::Done)
      std::fprintf(stderr,
                   "sweep: %s done in %.1f s: E = %.1f MPa, nu = %.3f, phi = %.2f deg, "
                   "psi = %.2f deg, q_peak = %.1f kPa\n",
                   label.c_str(), r.wall_seconds, m.young_modulus / 1e6, m.poisson_ratio,
                   m.peak_friction_deg, m.dilatancy_deg, m.peak_deviator / 1e3);
    else
      std::fprintf(stderr, "sweep: %s %s after %.1f s: %s\n", label.c_str(),
                   r.status == JobStatus::Failed ? "FAILED" : "stopped", r.wall_seconds,
                   r.error.c_str());
    line(true);
  }
  void line(bool force = false) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (!force && now - last_ < std::chrono::seconds(5)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const size_t left = total_ - skipped_ - done_ - failed_;
    double eta = NAN;
    if (timed_ > 0) {
      // Rows left (running ones half done) times the mean row, over the workers.
      const double mean = work_ / timed_;
      eta = (static_cast<double>(left) - 0.5 * running_) * mean / std::max(1, workers_);
    }
    std::fprintf(stderr,
                 "sweep: %zu/%zu done (%zu before), %d running, %zu failed, %zu left; "
                 "elapsed %s, ETA %s\n",
                 done_ + skipped_, total_, skipped_, running_, failed_, left,
                 clock_text(elapsed).c_str(), clock_text(eta).c_str());
  }

 private:
  using Clock = std::chrono::steady_clock;
  size_t total_, skipped_;
  int workers_;
  bool quiet_;
  int running_ = 0;
  size_t done_ = 0, failed_ = 0, timed_ = 0;
  double work_ = 0;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
};

int sweep(const SweepOptions& o) {
  if (o.table.empty() || o.out.empty()) {
    std::fprintf(stderr, "triax: sweep needs --table TABLE and --out DIR (or --merge DIR)\n");
    return 2;
  }
  // Everything is validated before anything runs (every rank does the same, so that under
  // mpirun all ranks stop at the same place).
  std::vector<SweepRow> rows;
  SweepTable table;
  try {
    table = load_sweep_table(o.table);
    rows = build_sweep_rows(o.config.file, o.config.sets, table);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  }
  if (o.config.threads >= 0)
    for (SweepRow& r : rows) r.config.test.threads = o.config.threads;
  const CheckpointPolicy checkpoint = checkpoint_policy_or_exit(o.checkpoint_every);
  if (o.task_index >= static_cast<int>(rows.size())) {
    std::fprintf(stderr, "triax: --task-index %d: the table has %zu rows (0 to %zu)\n",
                 o.task_index, rows.size(), rows.size() - 1);
    return 2;
  }
  const auto& interrupted = install_interrupt_flag();
  FarmOptions fo;
  fo.jobs = o.task_index >= 0 ? 1 : o.jobs;
  fo.stop = &interrupted;
  std::unique_ptr<Farm> farm;
  try {
    farm = o.task_index >= 0 ? make_local_farm(fo) : make_farm(fo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  }
  if (!farm->is_root()) {
    farm->serve();
    return 0;
  }
  const SweepManifest manifest = make_manifest(table, rows);
  try {
    ensure_output_dir(o.out);
    write_manifest(o.out, manifest);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  }
  // Resume: rows with a record of "done" for the same config are not run again.
  std::vector<FarmJob> jobs;
  std::map<int64_t, std::string> labels;
  size_t skipped = 0;
  for (const SweepRow& r : rows) {
    if (o.task_index >= 0 && r.index != o.task_index) continue;
    const std::string dir = (fs::path(o.out) / row_dir_name(r.index)).string();
    if (!o.force) {
      const auto rec = read_job_record(dir);
      if (rec && rec->result.status == JobStatus::Done &&
          same_config(rec->config_toml, manifest.rows[static_cast<size_t>(r.index)].config_toml)) {
        ++skipped;
        continue;
      }
    }
    FarmJob j;
    j.id = r.index;
    j.config = r.config;
    j.out_dir = dir;
    j.keep_curve = false;
    j.checkpoint = checkpoint;
    j.resume = !o.force;  // a row a killed sweep left unfinished continues from its checkpoint
    std::string cells;
    for (const std::string& s : r.sets) cells += (cells.empty() ? "" : " ") + s;
    j.label = "row " + std::to_string(r.index) + " (" + cells + ")";
    labels[j.id] = j.label;
    jobs.push_back(std::move(j));
  }
  const size_t total = o.task_index >= 0 ? 1 : rows.size();
  if (!o.quiet)
    std::fprintf(stderr, "sweep: %zu rows, %zu to run (%zu done before), %s\n", total, jobs.size(),
                 skipped, farm->describe().c_str());
  SweepProgress progress(total, skipped, farm->workers(), o.quiet);
  FarmEvents ev;
  ev.on_started = [&](int64_t, int) { progress.started(); };
  ev.on_finished = [&](const FarmResult& r) { progress.finished(r, labels[r.id]); };
  ev.on_tick = [&]() { progress.line(); };
  const auto t0 = std::chrono::steady_clock::now();
  if (!jobs.empty()) farm->run(jobs, ev);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  farm.reset();  // releases MPI workers
  const SweepReport rep = collect_report(o.out, manifest);
  if (o.task_index >= 0) {
    // One row of an array job: its record is all it writes (--merge builds the table).
    for (const SweepLine& l : rep.lines)
      if (l.index == o.task_index) {
        SweepReport one{rep.keys, {l}};
        if (!o.quiet) print_table(one);
        return l.status == JobStatus::Done ? 0 : l.status == JobStatus::Failed ? 1 : 3;
      }
    return 1;
  }
  try {
    write_report(o.out, rep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 1;
  }
  if (!o.quiet) print_table(rep);
  const int pending = count(rep, JobStatus::Pending) + count(rep, JobStatus::Stopped);
  const int failed = count(rep, JobStatus::Failed);
  std::printf(
      "sweep of %zu rows in %s: %d done, %d failed, %d pending; %.3f s -> sweep.csv, "
      "sweep.h5\n",
      rep.lines.size(), o.out.c_str(), count(rep, JobStatus::Done), failed, pending, wall);
  if (pending > 0) return 3;
  return failed > 0 ? 1 : 0;
}
}  // namespace

void add_sweep_command(CLI::App& app) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run one test per row of a table (a parameter study), each exactly as `triax run --config "
      "BASE --set KEY=VALUE ...` would, in DIR/row_NNNN/ (results.h5, results.xdmf, curve.csv, "
      "summary.json, row.json); then DIR/sweep.csv and DIR/sweep.h5: the row's values, status "
      "(done / failed "
      "+ why / pending), E, nu, phi, psi, q_peak, eps1 at peak, wall seconds, and the Coulomb "
      "envelope of each group of rows that differ only in test.sigma3_kpa. Rows that share a "
      "sample are prepared once.\n"
      "TABLE: CSV with a header of config keys, one row per test, values as for --set:\n"
      "    material.beta,test.sigma3_kpa\n    0,100\n    0.12,100\n"
      "or a TOML grid (TABLE ending .toml), each key a list, rows = the Cartesian product:\n"
      "    material.beta = [0, 0.05, 0.1, 0.15]\n    test.sigma3_kpa = [100, 200, 300]\n"
      "The table is checked before anything runs (a bad key or value names its row and "
      "column: exit 2). A rerun resumes: rows already done (same config) are skipped, a row "
      "left unfinished continues from its DIR/row_NNNN/checkpoint.h5 (--checkpoint-every; "
      "bitwise the uninterrupted row); --force reruns them all from the start. A failing row is "
      "recorded as failed and the others go on.\n"
      "Where: --jobs J rows at once here (each with test.threads threads, or --threads); "
      "`mpirun -n N triax sweep ...` hands rows to N ranks as they become free (rank 0 too); "
      "`--task-index K` runs only row K (SLURM `sbatch --array`), then `triax sweep --merge "
      "DIR` builds sweep.csv/h5 from the rows' records.\n"
      "Exit codes: 0 every row done, 1 some rows failed, 2 bad input, 3 stopped early (rows "
      "left pending; rerun to resume).");
  add_config_options(*cmd, opt->config);
  cmd->add_option("-t,--table", opt->table, "Sweep table: CSV, or a TOML grid (.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "Output directory (rows in DIR/row_NNNN/)");
  cmd->add_option("--jobs", opt->jobs, "Rows at once on this machine (ignored under mpirun)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--force", opt->force, "Rerun rows already done");
  cmd->add_option("--task-index", opt->task_index,
                  "Run only row K (0-based; e.g. $SLURM_ARRAY_TASK_ID), no sweep.csv")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--merge", opt->merge,
                  "Only build DIR/sweep.csv and sweep.h5 from the rows' records in DIR")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  add_checkpoint_option(*cmd, opt->checkpoint_every);
  cmd->footer(
      "Examples:\n"
      "  triax sweep --config assets/configs/quick.toml --table beta.toml --out out/beta --jobs 2\n"
      "  mpirun -n 8 triax sweep --config labenne.toml --table study.csv --out out/study -j 4\n"
      "  triax sweep --config quick.toml --table t.csv --out out/t --task-index "
      "$SLURM_ARRAY_TASK_ID\n"
      "  triax sweep --merge out/t");
  cmd->callback([opt]() {
    const int code = opt->merge.empty() ? sweep(*opt) : merge(opt->merge, opt->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
