// Slurm job-array scripts (engine/sweep/slurm): content and option checks. The scripts run under
// a real Slurm in tests/cli/validate/slurm_sweep.sh (label validate) and by hand in
// tests/cli/sweep_test.cpp.
#include "sweep/slurm.hpp"

#include <gtest/gtest.h>

#include "common/errors.hpp"

using namespace bs::sweep;
using bs::test::error_of;

namespace {

Sweep make() {
  return Sweep(SweepSpec::load_string("base = \"../scenarios/default.toml\"\n[[axis]]\nkey = "
                                      "\"pto.torque\"\nlinspace = [0.1, 0.2, 6]\n",
                                      std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/t.toml"),
               "runs/sw");
}

}  // namespace

TEST(SweepSlurm, ArrayAndGatherScripts) {
  const Sweep sw = make();
  SlurmOptions o;
  o.array_size = 4;
  o.partition = "short";
  o.time = "0:30:00";
  o.jobs = 2;
  o.executable = "/opt/bs/buoyscope";
  o.spec = "sweeps/it's.toml";
  o.workdir = "/home/u/study";
  o.format = bs::run::Format::hdf5;
  const SlurmScripts s = slurm_scripts(sw, o);
  EXPECT_EQ(s.array_path, "runs/sw/slurm/sweep.sbatch");
  EXPECT_EQ(s.gather_path, "runs/sw/slurm/gather.sbatch");
  const std::string& a = s.array_script;
  for (const char* line :
       {"#!/bin/bash\n", "#SBATCH --job-name=buoyscope-it_s\n",
        "#SBATCH --chdir=\"/home/u/study\"\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=0:30:00\n", "#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=2\n",
        "#SBATCH --output=\"/home/u/study/runs/sw/slurm/task-%a.log\"\n",
        "exec '/opt/bs/buoyscope' sweep 'sweeps/it'\\''s.toml' --out 'runs/sw' --format hdf5 -j 2 "
        "--task \"$SLURM_ARRAY_TASK_ID\" --array-size 4\n"})
    EXPECT_NE(a.find(line), std::string::npos) << line << "\n" << a;
  // The #SBATCH lines come before the first command (sbatch stops reading them there).
  EXPECT_LT(a.rfind("#SBATCH"), a.find("set -eu"));
  const std::string& g = s.gather_script;
  EXPECT_NE(g.find("exec '/opt/bs/buoyscope' sweep 'sweeps/it'\\''s.toml' --out 'runs/sw' "
                   "--format hdf5 --gather\n"),
            std::string::npos)
      << g;
  EXPECT_EQ(g.find("--array"), std::string::npos);
  EXPECT_EQ(s.submit_command,
            "jid=$(sbatch --parsable 'runs/sw/slurm/sweep.sbatch') && sbatch "
            "--dependency=afterany:${jid%%;*} 'runs/sw/slurm/gather.sbatch'");
}

TEST(SweepSlurm, OptionChecks) {
  const Sweep sw = make();
  SlurmOptions o;
  o.executable = "/b";
  o.spec = "s.toml";
  o.workdir = "/w";
  o.array_size = 7;
  EXPECT_NE(error_of([&] { slurm_scripts(sw, o); }).find("--array-size 7: allowed 1 to 6"),
            std::string::npos);
  o.array_size = 6;
  for (const char* t : {"30", "10:00", "2:00:00", "1-12", "1-12:30", "1-0:0:0", "UNLIMITED"})
    EXPECT_EQ(error_of([&] { check_slurm_time(t); }), "") << t;
  for (const char* t : {"", "1h", "2:00:00:00", "-1", "1:2:3\n#SBATCH --x"})
    EXPECT_NE(error_of([&] { check_slurm_time(t); }).find("not a Slurm time limit"),
              std::string::npos)
        << t;
  EXPECT_EQ(error_of([] { check_slurm_partition("gpu,cpu-long"); }), "");
  EXPECT_NE(error_of([] { check_slurm_partition("a b"); }).find("not a partition name"),
            std::string::npos);
  o.workdir = "/w\"x";
  EXPECT_NE(error_of([&] { slurm_scripts(sw, o); }).find("must not contain quotes"),
            std::string::npos);
}
