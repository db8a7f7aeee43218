// Sweep throughput (scripts/bench): the same 8-case froude-krylov sweep (Case I, 20 s runs, four
// clutch torques x two frequencies) with -j 1 and -j 2 worker processes, in cases per minute, and
// the parallel efficiency (throughput with -j 2 / (2 x throughput with -j 1)); then the shipped
// Case III frequency sweep (8 cases of 60 s, froude-krylov, as assets/sweeps/case3-frequency.toml
// was shipped then) and the shipped one (9 cases, cummins), with -j 2. Runs the buoyscope binary;
// wall time and the CPU time of the workers (children) are printed.
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Wall seconds of one sweep into a fresh folder (and its workers' CPU seconds).
double sweep_s(const std::string& spec, const std::string& out, int jobs, double& cpu) {
  fs::remove_all(out);
  const std::string cmd = std::string(BUOYSCOPE_EXE) + " sweep " + spec + " --out " + out + " -j " +
                          std::to_string(jobs) + " 2>/dev/null";
  const double c0 = children_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  const int st = std::system(cmd.c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cpu = children_cpu_s() - c0;
  if (st != 0) {
    std::fprintf(stderr, "bench_sweep: `%s` failed (%d)\n", cmd.c_str(), st);
    std::exit(1);
  }
  return s;
}

}  // namespace

int main() {
  const fs::path dir = fs::temp_directory_path() / "buoyscope-bench-sweep";
  fs::create_directories(dir);
  const std::string spec = (dir / "eight.toml").string();
  std::ofstream(spec) << "base = \"" << BUOYSCOPE_SOURCE_DIR
                      << "/assets/scenarios/default.toml\"\n"
                         "[set]\n\"solver.duration\" = 20.0\n\"hydro.model\" = \"froude-krylov\"\n"
                         "[[axis]]\nkey = \"pto.torque\"\nvalues = [0.05, 0.1, 0.17, 0.25]\n"
                         "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9]\n";
  const int cases = 8;
  double cpu1 = 0, cpu2 = 0;
  const double s1 = sweep_s(spec, (dir / "j1").string(), 1, cpu1);
  const double s2 = sweep_s(spec, (dir / "j2").string(), 2, cpu2);
  const double r1 = 60.0 * cases / s1, r2 = 60.0 * cases / s2;
  std::printf("sweep 8 cases FK 20 s, -j 1          %8.2f s wall  %8.2f s CPU  %8.1f cases/min\n",
              s1, cpu1, r1);
  std::printf("sweep 8 cases FK 20 s, -j 2          %8.2f s wall  %8.2f s CPU  %8.1f cases/min\n",
              s2, cpu2, r2);
  std::printf("sweep parallel efficiency -j 2       %8.2f  (speed-up %.2f)\n", r2 / (2 * r1),
              r2 / r1);
  // The Case III sweep as it was shipped when this line was written (8 x 60 s, froude-krylov,
  // 0.65-1.0 Hz, 3.2 cm), then the shipped one (9 x 60 s, cummins, 0.60-1.00 Hz).
  double cpu3 = 0;
  const std::string c3 = (dir / "case3-fk.toml").string();
  std::ofstream(c3) << "base = \"" << BUOYSCOPE_SOURCE_DIR
                    << "/assets/scenarios/case3-no-pendulum.toml\"\n"
                       "[set]\n\"waves.amplitude\" = 0.032\n\"solver.duration\" = 60.0\n"
                       "\"hydro.model\" = \"froude-krylov\"\n"
                       "[[axis]]\nkey = \"waves.frequency_hz\"\nlinspace = [0.65, 1.0, 8]\n";
  const double s3 = sweep_s(c3, (dir / "case3").string(), 2, cpu3);
  std::printf("sweep case3-frequency (8 x 60 s FK) -j 2 %6.2f s wall  %8.2f s CPU\n", s3, cpu3);
  double cpu4 = 0;
  const std::string c4 = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/case3-frequency.toml";
  const double s4 = sweep_s(c4, (dir / "case3-shipped").string(), 2, cpu4);
  std::printf("sweep case3-frequency shipped (9 x 60 s cummins) -j 2 %6.2f s wall  %8.2f s CPU\n",
              s4, cpu4);
  fs::remove_all(dir);
  return 0;
}
