// The driver of a fuzz target in the normal (gcc) build: the unit tier's fuzz smoke and
// regression test. Runs every input file given (files, or every file in the folders given: the
// seed corpus and tests/fuzz/regressions/<target>/), then -runs=N random mutations of them (bit
// flips, byte changes, inserted / erased / repeated ranges, splices of two inputs, cuts), from a
// fixed -seed so that a failure repeats. An input that crashes, aborts (a violated property, an
// unexpected exception) or runs past -timeout seconds is written to crash-<target>-<n> (or
// timeout-...) in the current folder and the process dies with it, failing the test; copy it to
// tests/fuzz/regressions/<target>/ once fixed. Flags follow libFuzzer's spelling, so a command
// line works with either build: fuzz_X [-runs=N] [-seed=S] [-max_len=L] [-timeout=T] PATH...
// (-report_slow=S, ours, saves every input slower than S seconds as slow-<target>-<n>).
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

std::vector<uint8_t> g_input;  // the input being run (written out if it kills the process)
char g_crash_name[512] = "crash-input";
char g_timeout_name[512] = "timeout-input";

void save(const char* name) {
  const int fd = open(name, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  size_t done = 0;
  while (done < g_input.size()) {
    const ssize_t n = write(fd, g_input.data() + done, g_input.size() - done);
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  close(fd);
  const char msg[] = "\nfuzz: the input is saved in ";
  (void)!write(2, msg, sizeof msg - 1);
  (void)!write(2, name, strlen(name));
  (void)!write(2, "\n", 1);
}

extern "C" void on_crash(int sig) {
  save(g_crash_name);
  signal(sig, SIG_DFL);
  raise(sig);
}

extern "C" void on_timeout(int) {
  save(g_timeout_name);
  const char msg[] = "fuzz: input ran past -timeout\n";
  (void)!write(2, msg, sizeof msg - 1);
  _exit(70);
}

std::vector<uint8_t> read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}
  size_t below(size_t n) { return n ? std::uniform_int_distribution<size_t>(0, n - 1)(rng_) : 0; }
  uint8_t byte() { return static_cast<uint8_t>(below(256)); }

  std::vector<uint8_t> mutate(const std::vector<std::vector<uint8_t>>& corpus, size_t max_len) {
    std::vector<uint8_t> d = corpus[below(corpus.size())];
    const size_t edits = 1 + below(6);
    for (size_t e = 0; e < edits; ++e) {
      switch (below(9)) {
        case 0:  // flip a bit
          if (!d.empty()) d[below(d.size())] ^= static_cast<uint8_t>(1u << below(8));
          break;
        case 1:  // a random byte
          if (!d.empty()) d[below(d.size())] = byte();
          break;
        case 2:  // an interesting byte (ASCII structure of the text formats)
          if (!d.empty()) {
            static const char special[] = "\n\r\t \"'=[]{},.:#-+0123456789eE\\/\0\xff";
            d[below(d.size())] = static_cast<uint8_t>(special[below(sizeof special - 1)]);
          }
          break;
        case 3: {  // insert random bytes
          const size_t n = 1 + below(8), at = below(d.size() + 1);
          std::vector<uint8_t> ins(n);
          for (auto& b : ins) b = byte();
          d.insert(d.begin() + static_cast<long>(at), ins.begin(), ins.end());
          break;
        }
        case 4:  // erase a range
          if (!d.empty()) {
            const size_t at = below(d.size()), n = 1 + below(std::min<size_t>(d.size() - at, 64));
            d.erase(d.begin() + static_cast<long>(at), d.begin() + static_cast<long>(at + n));
          }
          break;
        case 5:  // repeat a range
          if (!d.empty()) {
            const size_t at = below(d.size()), n = 1 + below(std::min<size_t>(d.size() - at, 64));
            std::vector<uint8_t> copy(d.begin() + static_cast<long>(at),
                                      d.begin() + static_cast<long>(at + n));
            d.insert(d.begin() + static_cast<long>(below(d.size() + 1)), copy.begin(), copy.end());
          }
          break;
        case 6: {  // splice: the head of this input, the tail of another
          const auto& o = corpus[below(corpus.size())];
          const size_t a = below(d.size() + 1), b = below(o.size() + 1);
          d.resize(a);
          d.insert(d.end(), o.begin() + static_cast<long>(b), o.end());
          break;
        }
        case 7:  // cut short
          d.resize(below(d.size() + 1));
          break;
        case 8:  // a little-endian integer at a random place: 0, -1, a large or a small value
          if (d.size() >= 4) {
            static const uint32_t values[] = {0u, 0xffffffffu, 0x7fffffffu, 1u, 0x10000u};
            const uint32_t v = values[below(5)];
            std::memcpy(d.data() + below(d.size() - 3), &v, 4);
          }
          break;
      }
    }
    if (d.size() > max_len) d.resize(max_len);
    return d;
  }

 private:
  std::mt19937 rng_;
};

}  // namespace

int main(int argc, char** argv) {
  long runs = 0;
  unsigned seed = 1;
  size_t max_len = 1 << 20;
  unsigned timeout = 60;
  double report_slow = 0;  // -report_slow=S: save inputs slower than S seconds as slow-<target>-N
  std::vector<std::filesystem::path> inputs;
  const std::string self = std::filesystem::path(argv[0]).filename().string();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto num = [&](const char* flag) { return std::stol(a.substr(std::strlen(flag))); };
    if (a.rfind("-runs=", 0) == 0)
      runs = num("-runs=");
    else if (a.rfind("-seed=", 0) == 0)
      seed = static_cast<unsigned>(num("-seed="));
    else if (a.rfind("-max_len=", 0) == 0)
      max_len = static_cast<size_t>(num("-max_len="));
    else if (a.rfind("-timeout=", 0) == 0)
      timeout = static_cast<unsigned>(num("-timeout="));
    else if (a.rfind("-report_slow=", 0) == 0)
      report_slow = std::stod(a.substr(13));
    else if (a[0] == '-') {
      std::fprintf(stderr, "%s: unknown flag %s\n", self.c_str(), a.c_str());
      return 2;
    } else if (std::filesystem::is_directory(a)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::recursive_directory_iterator(a))
        if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (std::filesystem::is_regular_file(a)) {
      inputs.emplace_back(a);
    } else {
      std::fprintf(stderr, "%s: no such input %s\n", self.c_str(), a.c_str());
      return 2;
    }
  }
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  std::snprintf(g_crash_name, sizeof g_crash_name, "crash-%s", self.c_str());
  std::snprintf(g_timeout_name, sizeof g_timeout_name, "timeout-%s", self.c_str());
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) signal(sig, on_crash);
  signal(SIGALRM, on_timeout);

  double slowest = 0, total = 0;
  auto execute = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    alarm(timeout);
    LLVMFuzzerTestOneInput(g_input.data(), g_input.size());
    alarm(0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    slowest = std::max(slowest, s);
    total += s;
    if (report_slow > 0 && s > report_slow) {
      static int n = 0;
      const std::string name = "slow-" + self + "-" + std::to_string(n++);
      save(name.c_str());
    }
  };
  std::vector<std::vector<uint8_t>> corpus;
  for (const auto& p : inputs) {
    g_input = read_all(p);
    std::fprintf(stderr, "%s: %s (%zu bytes)\n", self.c_str(), p.c_str(), g_input.size());
    execute();
    corpus.push_back(g_input);
  }
  if (corpus.empty()) corpus.emplace_back();
  Mutator m(seed);
  for (long r = 0; r < runs; ++r) {
    g_input = m.mutate(corpus, max_len);
    execute();
  }
  const long n = static_cast<long>(inputs.size()) + runs;
  std::printf(
      "%s: %ld executions (%zu inputs, %ld mutations, seed %u), 0 crashes; %.2f ms per "
      "execution, slowest %.3f s\n",
      self.c_str(), n, inputs.size(), runs, seed, n ? 1e3 * total / n : 0.0, slowest);
  return 0;
}
