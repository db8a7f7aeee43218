// One case in its folder; see case_run.hpp.
#include "sweep/case_run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "run/summary.hpp"

namespace bs::sweep {

namespace {

bool read_text(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

// The fields of a small JSON object written by this file ("" when absent or unreadable).
std::string field(const std::vector<run::JsonScalar>& v, const std::string& key) {
  for (const auto& s : v)
    if (s.key == key) return s.text;
  return "";
}

// An exclusive lock on OUT/.locks/<id>, released when destroyed (or when the process dies).
class CaseLock {
 public:
  CaseLock(const Sweep& sweep, const Case& c) {
    const std::string dir = sweep.out_dir() + "/.locks";
    make_dir(dir, "folder");
    const std::string path = dir + "/" + c.id;
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError("case " + c.id + " is being run by another process (" + path +
                       " is locked); two sweeps must not share " + sweep.out_dir());
    }
  }
  ~CaseLock() { ::close(fd_); }
  CaseLock(const CaseLock&) = delete;
  CaseLock& operator=(const CaseLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::string status_name(Status s) {
  return s == Status::done ? "done" : s == Status::failed ? "failed" : "pending";
}

CaseRecord read_case(const Sweep& sweep, const Case& c) {
  CaseRecord r;
  r.id = c.id;
  const std::string dir = sweep.case_dir(c);
  std::string text;
  if (read_text(dir + "/done.json", text)) {
    std::string want;
    try {
      want = digest(sweep.scenario(c).to_toml(false));
    } catch (const InputError&) {
      // Invalid now: not done, whatever ran before.
    }
    std::vector<run::JsonScalar> marker;
    try {
      marker = run::json_scalars(text, dir + "/done.json");
    } catch (const InputError&) {
    }
    if (!want.empty() && field(marker, "case") == c.id &&
        field(marker, "scenario_digest") == want && read_text(dir + "/summary.json", r.summary)) {
      r.status = Status::done;
      return r;
    }
    r.error = "stale: the case's scenario changed since it ran";
  }
  if (read_text(dir + "/failed.json", text)) {
    try {
      const auto f = run::json_scalars(text, dir + "/failed.json");
      r.status = Status::failed;
      r.error = field(f, "error");
      r.exit_code = std::atoi(field(f, "exit_code").c_str());
      if (r.exit_code == 0) r.exit_code = kExitInternal;
    } catch (const InputError& e) {
      r.status = Status::failed;
      r.exit_code = kExitInternal;
      r.error = e.what();
    }
  }
  return r;
}

void record_failure(const Sweep& sweep, const Case& c, int exit_code, const std::string& error) {
  const std::string dir = sweep.case_dir(c);
  make_dir(dir, "folder");
  const Json marker = {{"case", c.id}, {"exit_code", exit_code}, {"error", error}};
  write_file_atomic(dir + "/failed.json", json_line(marker) + "\n");
}

CaseRecord run_case(const Sweep& sweep, const Case& c, run::Format format) {
  const std::string dir = sweep.case_dir(c);
  make_dir(dir, "folder");
  CaseLock lock(sweep, c);
  // A marker of an earlier run must not outlive the files this run replaces.
  std::remove((dir + "/done.json").c_str());
  std::remove((dir + "/failed.json").c_str());
  CaseRecord r;
  r.id = c.id;
  try {
    const Scenario s = sweep.scenario(c);
    run::RunOptions opt;
    opt.format = format;
    const run::RunResult res = run::run_scenario(s, sweep.spec().base, opt);
    const Json marker = {{"case", c.id}, {"scenario_digest", digest(s.to_toml(false))}};
    write_file_atomic(dir + "/done.json", json_line(marker) + "\n");
    r.status = Status::done;
    r.summary = res.summary_json;
    return r;
  } catch (const InputError& e) {
    r.exit_code = kExitInput;
    r.error = e.what();
  } catch (const ModelError& e) {
    r.exit_code = kExitModel;
    r.error = e.what();
  } catch (const std::exception& e) {
    r.exit_code = kExitInternal;
    r.error = std::string("internal error: ") + e.what();
  }
  r.status = Status::failed;
  record_failure(sweep, c, r.exit_code, r.error);
  return r;
}

}  // namespace bs::sweep
