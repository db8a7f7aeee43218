// Sweeps as Slurm job arrays (`buoyscope sweep SPEC --out DIR --slurm`): no scheduler of our
// own, Slurm runs the tasks. Two batch scripts in DIR/slurm/:
//   sweep.sbatch   a job array of M tasks; task K runs `buoyscope sweep SPEC --out DIR --task K
//                  --array-size M` (the cases with index % M == K, sweep/distribute.hpp) with
//                  -j workers on --cpus-per-task CPUs
//   gather.sbatch  `buoyscope sweep SPEC --out DIR --gather`: the table, submitted to run after
//                  every task has ended (afterany)
// and submit.sh with the two sbatch commands. The scripts change to the folder the sweep was
// prepared in (--chdir), so SPEC and DIR mean what they meant there and every case's
// scenario.resolved.toml is the one a local run writes.
#pragma once

#include <string>

#include "run/run.hpp"
#include "sweep/cases.hpp"

namespace bs::sweep {

struct SlurmOptions {
  int array_size = 0;      // tasks (1 .. number of cases)
  std::string partition;   // "" = the cluster's default
  std::string time;        // "" = the partition's default; else sbatch's --time syntax
  int jobs = 1;            // workers per task (= --cpus-per-task)
  std::string executable;  // absolute path of buoyscope
  std::string spec;        // the sweep file, as given
  std::string workdir;     // absolute: where SPEC and DIR are relative to
  run::Format format = run::Format::both;
};

struct SlurmScripts {
  std::string array_path, gather_path, submit_path;
  std::string array_script, gather_script;
  std::string submit_command;  // what to type (also in submit.sh)
};

// InputError unless `t` is sbatch --time syntax: MIN, MIN:SEC, H:M:S, D-H, D-H:M, D-H:M:S.
void check_slurm_time(const std::string& t);
// InputError unless `p` is a partition name (or comma-separated list).
void check_slurm_partition(const std::string& p);

SlurmScripts slurm_scripts(const Sweep& sweep, const SlurmOptions& options);
// Writes the scripts into DIR/slurm/ (atomically) and returns them.
SlurmScripts write_slurm_scripts(const Sweep& sweep, const SlurmOptions& options);

}  // namespace bs::sweep
