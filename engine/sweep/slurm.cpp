// Slurm job-array scripts; see slurm.hpp.
#include "sweep/slurm.hpp"

#include <sys/stat.h>

#include <cctype>
#include <filesystem>
#include <regex>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::sweep {

namespace fs = std::filesystem;

namespace {

// A word for the shell, in single quotes.
std::string sh(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A path for an #SBATCH line (sbatch reads these lines itself, not through a shell).
std::string sbatch_path(const std::string& what, const std::string& p) {
  if (p.find_first_of("\"\n\r") != std::string::npos)
    throw InputError(what + " '" + p + "': a path for Slurm must not contain quotes or newlines");
  return "\"" + p + "\"";
}

std::string absolute(const std::string& workdir, const std::string& p) {
  fs::path q(p);
  if (q.is_relative()) q = fs::path(workdir) / q;
  return q.lexically_normal().string();
}

std::string header(const std::string& name, const SlurmOptions& o) {
  std::string h;
  h += "#SBATCH --job-name=" + name + "\n";
  h += "#SBATCH --chdir=" + sbatch_path("working folder", o.workdir) + "\n";
  if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) h += "#SBATCH --time=" + o.time + "\n";
  return h;
}

}  // namespace

void check_slurm_time(const std::string& t) {
  static const std::regex ok(
      R"(^(\d+|\d+:\d{1,2}|\d+:\d{1,2}:\d{1,2}|\d+-\d+|\d+-\d+:\d{1,2}|\d+-\d+:\d{1,2}:\d{1,2}|UNLIMITED|INFINITE)$)");
  if (!std::regex_match(t, ok))
    throw InputError("--time " + t +
                     ": not a Slurm time limit; allowed: MINUTES, MINUTES:SECONDS, "
                     "HOURS:MINUTES:SECONDS, DAYS-HOURS, DAYS-HOURS:MINUTES, "
                     "DAYS-HOURS:MINUTES:SECONDS (e.g. 30, 2:00:00, 1-12)");
}

void check_slurm_partition(const std::string& p) {
  static const std::regex ok(R"(^[A-Za-z0-9_.\-]+(,[A-Za-z0-9_.\-]+)*$)");
  if (!std::regex_match(p, ok))
    throw InputError("--partition " + p +
                     ": not a partition name (letters, digits, '_', '.', '-'; a list with ',')");
}

SlurmScripts slurm_scripts(const Sweep& sweep, const SlurmOptions& o) {
  const std::size_t cases = sweep.cases().size();
  if (o.array_size < 1 || static_cast<std::size_t>(o.array_size) > cases)
    throw InputError("--array-size " + std::to_string(o.array_size) + ": allowed 1 to " +
                     std::to_string(cases) + " (the number of cases)");
  if (!o.time.empty()) check_slurm_time(o.time);
  if (!o.partition.empty()) check_slurm_partition(o.partition);
  const std::string out = sweep.out_dir();
  const std::string out_abs = absolute(o.workdir, out);
  std::string stem = fs::path(o.spec).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  const std::string name = "buoyscope-" + stem;
  const std::string fmt = run::format_name(o.format);
  const std::string cmd =
      sh(o.executable) + " sweep " + sh(o.spec) + " --out " + sh(out) + " --format " + fmt;

  SlurmScripts s;
  s.array_path = out + "/slurm/sweep.sbatch";
  s.gather_path = out + "/slurm/gather.sbatch";
  s.submit_path = out + "/slurm/submit.sh";
  const std::string M = std::to_string(o.array_size), J = std::to_string(o.jobs);
  s.submit_command = "jid=$(sbatch --parsable " + sh(s.array_path) +
                     ") && sbatch --dependency=afterany:${jid%%;*} " + sh(s.gather_path);
  s.array_script =
      "#!/bin/bash\n"
      "# buoyscope sweep " +
      o.spec + " as a Slurm job array of " + M + " tasks over " + std::to_string(cases) +
      " cases: task K runs the cases with index % " + M +
      " == K.\n"
      "# Submit from " +
      o.workdir +
      " (the table is gathered when every task has ended):\n"
      "#   " +
      s.submit_command + "\n" + header(name, o) + "#SBATCH --array=0-" +
      std::to_string(o.array_size - 1) +
      "\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=" +
      J +
      "\n"
      "#SBATCH --output=" +
      sbatch_path("--out", out_abs + "/slurm/task-%a.log") +
      "\n"
      "set -eu\n"
      "exec " +
      cmd + " -j " + J + " --task \"$SLURM_ARRAY_TASK_ID\" --array-size " + M + "\n";
  s.gather_script =
      "#!/bin/bash\n"
      "# The table of buoyscope sweep " +
      o.spec +
      " (OUT/sweep.csv, OUT/sweep.h5) once the\n"
      "# tasks of sweep.sbatch have ended; its exit status says whether every case is done.\n" +
      header(name + "-gather", o) +
      "#SBATCH --ntasks=1\n"
      "#SBATCH --output=" +
      sbatch_path("--out", out_abs + "/slurm/gather.log") +
      "\n"
      "set -eu\n"
      "exec " +
      cmd + " --gather\n";
  return s;
}

SlurmScripts write_slurm_scripts(const Sweep& sweep, const SlurmOptions& o) {
  SlurmScripts s = slurm_scripts(sweep, o);
  make_dir(sweep.out_dir() + "/slurm", "folder");
  write_file_atomic(s.array_path, s.array_script);
  write_file_atomic(s.gather_path, s.gather_script);
  write_file_atomic(s.submit_path,
                    "#!/bin/sh\n# Submit the sweep's job array and its gather "
                    "step (run from " +
                        o.workdir + ").\nset -e\ncd " + sh(o.workdir) + "\n" + s.submit_command +
                        "\n");
  for (const auto& p : {s.array_path, s.gather_path, s.submit_path}) ::chmod(p.c_str(), 0755);
  return s;
}

}  // namespace bs::sweep
