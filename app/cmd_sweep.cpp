// `buoyscope sweep`: a parameter sweep (engine/sweep) on this machine (-j worker processes), over
// MPI ranks (under mpirun) or as a Slurm job array (--slurm, --task, --gather).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/process.hpp"
#include "sweep/case_run.hpp"
#include "sweep/cases.hpp"
#include "sweep/distribute.hpp"
#include "sweep/local_runner.hpp"
#include "sweep/mpi_runner.hpp"
#include "sweep/slurm.hpp"
#include "sweep/table.hpp"
#include "sweep/worker.hpp"

namespace bs::app {
namespace {

using namespace bs::sweep;

const char* kDescription =
    "Runs every case of the sweep file SPEC (a base scenario, [set] overrides, [[axis]] keys with\n"
    "values / linspace / logspace combined as a grid or zipped, [[perturb]] replicas; format in\n"
    "engine/sweep/spec.hpp and README \"Sweeps\") and writes into DIR:\n"
    "  cases/<case-id>/   a normal run directory per case (scenario.resolved.toml, summary.json,\n"
    "                     timeseries.csv and/or run.h5) and done.json, written last\n"
    "  sweep.csv, sweep.h5  one row per case: case, status, the axis and perturbed keys,\n"
    "                     replica, every scalar of summary.json, error\n"
    "Cases run in worker processes (a failing case is recorded in cases/<id>/failed.json and the\n"
    "others go on). A rerun skips the cases that are done and runs the others (resumable).\n"
    "Under mpirun the cases are shared among the ranks and rank 0 writes the table; --slurm\n"
    "writes a job array (DIR/slurm/) and prints the sbatch command. Exit status: 0 when every\n"
    "case is done, else that of the first failed case (2 bad input, 3 model error, 4 crash),\n"
    "5 when cases are still pending (--gather before the tasks ran), 130 when interrupted.\n";

std::string self_exe() {
  const std::string p = executable_path();
  if (p.empty()) throw InputError("cannot find the buoyscope executable (/proc/self/exe)");
  return p;
}

std::string first_line(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl) + " ...";
}

std::string duration_text(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(b, sizeof b, "%dh%02dm", static_cast<int>(s) / 3600,
                  static_cast<int>(s) % 3600 / 60);
  return b;
}

// Progress of a sweep's share on stderr (--progress): a bar (auto on a terminal), a line per
// finished case (plain, auto otherwise), or only the failed cases (none).
class SweepProgress {
 public:
  SweepProgress(std::string who, std::size_t total, std::size_t skipped, ProgressMode mode)
      : who_(std::move(who)),
        total_(total),
        done_(skipped),
        tty_(mode == ProgressMode::Bar || (mode == ProgressMode::Auto && isatty(STDERR_FILENO))),
        quiet_(mode == ProgressMode::None),
        start_(now()) {}

  void operator()(const WorkerEvent& e) {
    running_ = e.running;
    if (e.kind == WorkerEvent::finished) {
      ++finished_;
      if (e.record.status == Status::done) ++done_;
      if (e.record.status == Status::failed) ++failed_;
      if (e.record.status == Status::pending) ++interrupted_;
      if (tty_) std::fprintf(stderr, "\r\033[K");
      if (e.record.status == Status::failed)
        std::fprintf(stderr, "%s%s FAILED (exit %d): %s\n", who_.c_str(), e.c->id.c_str(),
                     e.record.exit_code, first_line(e.record.error).c_str());
      else if (!tty_ && !quiet_ && e.record.status == Status::done)
        std::fprintf(stderr, "%s%s done in %.1f s  [%s]\n", who_.c_str(), e.c->id.c_str(), e.wall_s,
                     counts().c_str());
    }
    if (tty_) bar();
  }

  void finish() {
    if (tty_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  static double now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  }
  std::string counts() const {
    const double el = now() - start_;
    const std::size_t left = total_ - done_ - failed_ - interrupted_;
    std::string s = std::to_string(done_) + "/" + std::to_string(total_) + " done, " +
                    std::to_string(failed_) + " failed, " + std::to_string(running_) +
                    " running, elapsed " + duration_text(el);
    if (finished_ > 0 && left > 0) s += ", ETA " + duration_text(el / finished_ * left);
    return s;
  }
  void bar() {
    const int width = 24;
    const double f = total_ ? static_cast<double>(done_ + failed_) / total_ : 1.0;
    const int fill = static_cast<int>(f * width);
    std::fprintf(stderr, "\r%ssweep [%s%s] %s ", who_.c_str(), std::string(fill, '#').c_str(),
                 std::string(width - fill, '.').c_str(), counts().c_str());
    std::fflush(stderr);
  }

  std::string who_;
  std::size_t total_, done_, failed_ = 0, interrupted_ = 0, finished_ = 0;
  int running_ = 0;
  bool tty_, quiet_;
  double start_;
};

struct Plan {
  std::string spec_path, out;
  int jobs = 1;
  run::Format format = run::Format::both;
  ProgressMode progress = ProgressMode::Auto;
};

// Runs the pending cases of `mine` with worker processes; returns one record per case of `mine`.
std::vector<CaseRecord> run_share(const Sweep& sw, const std::vector<const Case*>& mine,
                                  const Plan& plan, const std::string& who, bool& interrupted) {
  std::vector<CaseRecord> records;
  std::vector<const Case*> todo;
  std::vector<std::size_t> slot;
  for (const Case* c : mine) {
    records.push_back(read_case(sw, *c));
    if (records.back().status != Status::done) {
      todo.push_back(c);
      slot.push_back(records.size() - 1);
    }
  }
  const std::size_t skipped = mine.size() - todo.size();
  std::fprintf(stderr, "%ssweep %s: %zu cases, %zu already done, running %zu on %d worker%s\n",
               who.c_str(), plan.spec_path.c_str(), mine.size(), skipped, todo.size(),
               std::min<int>(plan.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))),
               plan.jobs > 1 ? "s" : "");
  SweepProgress progress(who, mine.size(), skipped, plan.progress);
  LocalOptions opt;
  opt.jobs = plan.jobs;
  opt.worker_argv = {self_exe(),
                     "sweep",
                     plan.spec_path,
                     "--out",
                     plan.out,
                     "--format",
                     run::format_name(plan.format)};
  opt.on_event = [&](const WorkerEvent& e) { progress(e); };
  LocalResult res = run_local(sw, todo, opt);
  progress.finish();
  for (std::size_t i = 0; i < todo.size(); ++i) records[slot[i]] = res.records[i];
  interrupted = res.interrupted;
  return records;
}

// The closing lines: counts, the failed cases, the files written.
void report(const std::vector<CaseRecord>& records, const std::string& table_dir) {
  std::size_t done = 0, failed = 0, pending = 0;
  for (const auto& r : records) {
    done += r.status == Status::done;
    failed += r.status == Status::failed;
    pending += r.status == Status::pending;
  }
  std::fprintf(stderr, "sweep: %zu cases: %zu done, %zu failed, %zu pending\n", records.size(),
               done, failed, pending);
  int shown = 0;
  for (const auto& r : records)
    if (r.status == Status::failed && shown++ < 10)
      std::fprintf(stderr, "  %s failed (exit %d): %s\n", r.id.c_str(), r.exit_code,
                   first_line(r.error).c_str());
  if (!table_dir.empty())
    std::fprintf(stderr, "wrote %s/sweep.csv, %s/sweep.h5\n", table_dir.c_str(), table_dir.c_str());
}

int dry_run(const Sweep& sw) {
  const auto& s = sw.spec();
  std::cout << "sweep " << s.path << (s.description.empty() ? "" : ": " + s.description) << "\n"
            << "base " << s.base << ", combine " << (s.combine == Combine::zip ? "zip" : "grid")
            << ", " << sw.cases().size() << " cases, output " << sw.out_dir() << "\n";
  std::vector<std::string> head = {"case", "status"};
  for (const auto& k : sw.keys()) head.push_back(k);
  if (!s.perturb.empty()) head.push_back("replica");
  std::vector<std::vector<std::string>> rows;
  std::size_t to_run = 0, invalid = 0;
  for (const auto& c : sw.cases()) {
    const CaseRecord r = read_case(sw, c);
    std::string st = c.error.empty() ? status_name(r.status) : "invalid";
    if (r.status == Status::pending && !r.error.empty() && c.error.empty()) st = "stale";
    invalid += !c.error.empty();
    to_run += r.status != Status::done && c.error.empty();
    std::vector<std::string> row = {c.id, st};
    for (const auto& v : c.values) row.push_back(v.text);
    if (!s.perturb.empty()) row.push_back(std::to_string(c.replica));
    if (!c.error.empty()) row.push_back("  " + c.error);
    rows.push_back(row);
  }
  std::vector<std::size_t> w(head.size());
  for (std::size_t i = 0; i < head.size(); ++i) {
    w[i] = head[i].size();
    for (const auto& r : rows) w[i] = std::max(w[i], r[i].size());
  }
  auto print = [&](const std::vector<std::string>& r) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i)
      line +=
          i < w.size() && i + 1 < r.size() ? r[i] + std::string(w[i] - r[i].size() + 2, ' ') : r[i];
    std::cout << line << "\n";
  };
  print(head);
  for (const auto& r : rows) print(r);
  std::cout << to_run << " of " << sw.cases().size() << " cases to run";
  if (invalid)
    std::cout << "; " << invalid << " invalid (not run: recorded as failed with the reason above)";
  std::cout << "\n";
  return 0;
}

int run_one_case(const Sweep& sw, const std::string& id, run::Format format) {
  become_worker();
  const Case& c = sw.find(id);
  const CaseRecord r = run_case(sw, c, format);
  if (r.status == Status::failed) {
    std::cerr << "buoyscope sweep: case " << id << " failed: " << r.error << "\n";
    return r.exit_code;
  }
  std::cerr << "case " << id << " done: " << sw.case_dir(c) << "\n";
  return 0;
}

int run_slurm(const Sweep& sw, const Plan& plan, std::optional<long> array_size,
              const std::optional<std::string>& partition, const std::optional<std::string>& time) {
  SlurmOptions o;
  o.array_size = static_cast<int>(
      array_size.value_or(static_cast<long>(std::min<std::size_t>(sw.cases().size(), 1000))));
  o.partition = partition.value_or("");
  o.time = time.value_or("");
  o.jobs = plan.jobs;
  o.executable = self_exe();
  o.spec = plan.spec_path;
  o.workdir = std::filesystem::current_path().string();
  o.format = plan.format;
  make_dir(sw.out_dir());
  const SlurmScripts s = write_slurm_scripts(sw, o);
  std::cout << "wrote " << s.array_path << " (" << o.array_size << " tasks for "
            << sw.cases().size() << " cases), " << s.gather_path << ", " << s.submit_path
            << "\nsubmit with:\n  " << s.submit_command << "\n";
  return 0;
}

// Under mpirun: this rank's share, then rank 0 gathers the records and writes the table.
int run_mpi(const Sweep& sw, const Plan& plan) {
  MpiWorld world;
  const std::string who =
      "[rank " + std::to_string(world.rank()) + "/" + std::to_string(world.size()) + "] ";
  std::string payload;
  bool interrupted = false;
  try {
    make_dir(sw.out_dir());
    payload =
        "R" + pack(run_share(sw, share(sw, world.rank(), world.size()), plan, who, interrupted));
  } catch (const InputError& e) {
    payload = "E" + std::to_string(kExitInput) + who + e.what();
  } catch (const std::exception& e) {
    payload = "E" + std::to_string(kExitInternal) + who + "internal error: " + e.what();
  }
  const std::vector<std::string> all = world.gather(payload);
  int code = 0;
  if (world.rank() == 0) {
    std::vector<CaseRecord> records(sw.cases().size());
    for (const auto& p : all) {
      if (p.rfind("E", 0) == 0) {
        std::cerr << "buoyscope sweep: error: " << p.substr(2) << "\n";
        code = code ? code : p[1] - '0';
        continue;
      }
      for (auto& r : unpack(p.substr(1))) records[sw.find(r.id).index] = std::move(r);
    }
    if (!code) {
      write_table(sw, make_table(sw, records));
      report(records, sw.out_dir());
      code = exit_status(records);
    }
  }
  code = world.broadcast(code);
  return interrupted ? kExitInterrupted : code;
}

int run(Args& args) {
  Plan plan;
  auto out = args.value("--out");
  plan.jobs = static_cast<int>(args.integer("-j", 1, 1024).value_or(1));
  plan.progress = progress_mode(args);
  plan.format = run::parse_format(args.value("--format").value_or("both"), "--format");
  const bool dry = args.flag("--dry-run"), slurm = args.flag("--slurm"),
             gather = args.flag("--gather");
  const auto array_size = args.integer("--array-size", 1, 1000000);
  const auto partition = args.value("--partition");
  const auto time = args.value("--time");
  const auto task = args.integer("--task", 0, 999999);
  const auto case_id = args.value("--case");
  plan.spec_path = args.positional("SPEC.toml");
  args.finish();
  const int modes = dry + slurm + gather + (task ? 1 : 0) + (case_id ? 1 : 0);
  if (modes > 1)
    throw InputError("--dry-run, --slurm, --task, --gather and --case exclude each other");
  if ((partition || time) && !slurm) throw InputError("--partition and --time go with --slurm");
  if (array_size && !slurm && !task) throw InputError("--array-size goes with --slurm or --task");
  if (task && !array_size) throw InputError("--task K needs --array-size M (the number of tasks)");
  if (task && *task >= *array_size)
    throw InputError("--task " + std::to_string(*task) + ": allowed 0 to " +
                     std::to_string(*array_size - 1) + " (--array-size " +
                     std::to_string(*array_size) + ")");
  plan.out = out.value_or(default_out_dir(plan.spec_path));

  const Sweep sw(SweepSpec::load_file(plan.spec_path), plan.out);
  if (dry) return dry_run(sw);
  if (case_id) return run_one_case(sw, *case_id, plan.format);
  if (slurm) return run_slurm(sw, plan, array_size, partition, time);
  if (gather) {
    std::vector<CaseRecord> records;
    for (const auto& c : sw.cases()) records.push_back(read_case(sw, c));
    make_dir(sw.out_dir());
    write_table(sw, make_table(sw, records));
    report(records, sw.out_dir());
    return exit_status(records);
  }
  if (task) {
    if (static_cast<std::size_t>(*array_size) > sw.cases().size())
      throw InputError("--array-size " + std::to_string(*array_size) + ": more tasks than the " +
                       std::to_string(sw.cases().size()) + " cases");
    make_dir(sw.out_dir());
    bool interrupted = false;
    const std::string who =
        "[task " + std::to_string(*task) + "/" + std::to_string(*array_size) + "] ";
    const auto records =
        run_share(sw, share(sw, static_cast<int>(*task), static_cast<int>(*array_size)), plan, who,
                  interrupted);
    report(records, "");
    return interrupted ? kExitInterrupted : exit_status(records);
  }
  if (const int n = mpi_launch_size(); n > 0 && (mpi_built() || n > 1)) return run_mpi(sw, plan);
  make_dir(sw.out_dir());
  bool interrupted = false;
  const auto records = run_share(sw, share(sw, 0, 1), plan, "", interrupted);
  write_table(sw, make_table(sw, records));
  report(records, sw.out_dir());
  if (interrupted) {
    std::fprintf(stderr, "sweep: interrupted; run the same command again to resume\n");
    return kExitInterrupted;
  }
  return exit_status(records);
}

Register reg({"sweep",
              "run a parameter sweep locally, over MPI ranks or as a Slurm job array",
              "SPEC.toml",
              kDescription,
              {{"--out", "DIR", "output folder (default captures/sweeps/<SPEC name>)"},
               {"-j", "N",
                "worker processes at once on this machine (per MPI rank or Slurm "
                "task; default 1)"},
               {"--format", "F", "time series of each case: csv, hdf5 or both (default both)"},
               {"--dry-run", "", "list the cases, their values and their state; run nothing"},
               {"--slurm", "",
                "write DIR/slurm/sweep.sbatch (a job array), gather.sbatch and submit.sh and print "
                "the sbatch command; run nothing"},
               {"--array-size", "M",
                "Slurm tasks (default: one per case, at most 1000); with --task: the number of "
                "tasks the cases are shared among"},
               {"--partition", "P", "Slurm partition of the job array and the gather job"},
               {"--time", "T", "Slurm time limit per task (sbatch --time syntax, e.g. 2:00:00)"},
               {"--task", "K",
                "run share K of --array-size M (the cases with index % M == K), as a job-array "
                "task does; writes no table"},
               {"--gather", "",
                "write the table from the case folders (after the tasks); run "
                "nothing"},
               {"--case", "ID", "run the one case ID in this process (what a worker does)"},
               progress_option()},
              run});

}  // namespace
}  // namespace bs::app
