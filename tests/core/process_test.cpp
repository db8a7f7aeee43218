// Child processes (core/process.hpp): exit codes and signals passed back, output captured and
// redirected, the environment passed, a missing program named, a child stopped on an interrupt
// or when its Child is destroyed, a forked function's answer.
#include "core/process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/interrupt.hpp"

using namespace bs;

namespace {

SpawnOptions sh(const std::string& script) {
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", script};
  return o;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool alive(pid_t pid) {
  return ::kill(pid, 0) == 0;
}

}  // namespace

TEST(Process, ExitCodeIsPassedBack) {
  const ExitStatus s = run_process(sh("exit 7"));
  EXPECT_TRUE(s.exited());
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code, 7);
  EXPECT_EQ(s.signal, 0);
  EXPECT_EQ(s.shell_code(), 7);
  EXPECT_EQ(s.describe(), "exited with status 7");
  EXPECT_TRUE(run_process(sh("exit 0")).ok());
}

TEST(Process, SignalIsReported) {
  const ExitStatus s = run_process(sh("kill -9 $$"));
  EXPECT_TRUE(s.signaled());
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.signal, SIGKILL);
  EXPECT_EQ(s.shell_code(), 128 + SIGKILL);
  EXPECT_EQ(s.describe(), "killed by signal 9 (Killed)");
}

TEST(Process, OutputIsCapturedAndStreamsGoWhereAsked) {
  SpawnOptions o = sh("echo out; echo err >&2");
  o.out = Redirect::Capture();
  o.err = Redirect::Capture();
  std::string text;
  EXPECT_TRUE(run_process(o, &text).ok());
  EXPECT_EQ(text, "out\nerr\n");

  o.err = Redirect::Null();  // only stdout captured
  EXPECT_TRUE(run_process(o, &text).ok());
  EXPECT_EQ(text, "out\n");

  const std::string dir = testing::TempDir() + "/process_test_files";
  std::filesystem::create_directories(dir);
  o.out = Redirect::Null();
  o.err = Redirect::File(dir + "/err.log");
  EXPECT_TRUE(run_process(o, &text).ok());
  EXPECT_EQ(text, "");
  EXPECT_EQ(slurp(dir + "/err.log"), "err\n");

  // stdin from /dev/null: `cat` ends at once.
  SpawnOptions c;
  c.argv = {"/bin/cat"};
  c.in = Redirect::Null();
  c.out = Redirect::Capture();
  EXPECT_TRUE(run_process(c, &text).ok());
  EXPECT_EQ(text, "");

  // A redirect file that cannot be written is an InputError naming it.
  o.err = Redirect::File(dir + "/no/such/folder/err.log");
  try {
    run_process(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/no/such/folder/err.log: cannot write"),
              std::string::npos)
        << e.what();
  }
}

TEST(Process, LargeOutputDoesNotBlockTheChild) {
  SpawnOptions o = sh("head -c 1000000 /dev/zero");
  o.out = Redirect::Capture();
  std::string text;
  EXPECT_TRUE(run_process(o, &text).ok());
  EXPECT_EQ(text.size(), 1000000u);
}

TEST(Process, MissingProgramIsAClearError) {
  SpawnOptions o;
  o.argv = {"/nonexistent/buoyscope-no-such-program", "x"};
  try {
    spawn(o);
    FAIL() << "no error";
  } catch (const SpawnError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/buoyscope-no-such-program: cannot start (No such file or directory)");
    EXPECT_EQ(e.error(), ENOENT);
    EXPECT_EQ(e.cause(), "No such file or directory");
  }
  // A SpawnError is bad input/environment for the command-line program (exit 2).
  EXPECT_THROW(run_process(o), InputError);
}

TEST(Process, EnvironmentAdditionsArePassed) {
  ::setenv("BUOYSCOPE_PROCESS_TEST_KEEP", "kept", 1);
  ::setenv("BUOYSCOPE_PROCESS_TEST_OVERRIDE", "old", 1);
  SpawnOptions o =
      sh("echo $BUOYSCOPE_PROCESS_TEST_KEEP $BUOYSCOPE_PROCESS_TEST_OVERRIDE "
         "$BUOYSCOPE_PROCESS_TEST_NEW; env | grep -c BUOYSCOPE_PROCESS_TEST_OVERRIDE=");
  o.env = {"BUOYSCOPE_PROCESS_TEST_OVERRIDE=new", "BUOYSCOPE_PROCESS_TEST_NEW=added"};
  o.out = Redirect::Capture();
  std::string text;
  EXPECT_TRUE(run_process(o, &text).ok());
  EXPECT_EQ(text, "kept new added\n1\n");  // the override replaces the variable, once
  ::unsetenv("BUOYSCOPE_PROCESS_TEST_KEEP");
  ::unsetenv("BUOYSCOPE_PROCESS_TEST_OVERRIDE");
}

TEST(Process, TryWaitDoesNotBlockAndReadsOutputAsItComes) {
  SpawnOptions o = sh("echo first; sleep 0.3; echo second");
  o.out = Redirect::Capture();
  Child c = spawn(o);
  EXPECT_TRUE(c.running());
  EXPECT_FALSE(c.try_wait().has_value());
  while (c.output().empty()) c.read_output(50);
  EXPECT_EQ(c.output(), "first\n");
  std::optional<ExitStatus> s;
  while (!(s = c.try_wait())) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(s->ok());
  EXPECT_FALSE(c.running());
  EXPECT_EQ(c.output(), "first\nsecond\n");
}

TEST(Process, ChildIsStoppedWhenDestroyedOrKilled) {
  pid_t pid = -1;
  {
    Child c = spawn(sh("exec sleep 30"));
    pid = c.pid();
    EXPECT_TRUE(alive(pid));
  }  // SIGTERM and reaped: no zombie left
  EXPECT_FALSE(alive(pid));

  Child c = spawn(sh("exec sleep 30"));
  c.kill(SIGKILL);
  const ExitStatus s = c.wait();
  EXPECT_EQ(s.signal, SIGKILL);

  // OnDrop::wait: the destructor waits for the child to end on its own.
  const auto t0 = std::chrono::steady_clock::now();
  {
    SpawnOptions o = sh("sleep 0.3");
    o.on_drop = SpawnOptions::OnDrop::wait;
    Child w = spawn(o);
  }
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(250));
}

TEST(Process, InterruptIsForwardedToTheChild) {
  InterruptGuard guard;
  Child c = spawn(sh("exec sleep 30"));
  std::thread t([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ::kill(::getpid(), SIGTERM);  // this process: only sets the flag under the guard
  });
  const auto t0 = std::chrono::steady_clock::now();
  const ExitStatus s = c.wait(true);
  t.join();
  EXPECT_TRUE(interrupt_requested());
  EXPECT_EQ(s.signal, SIGTERM);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  InterruptGuard::reset();
}

TEST(Process, ForkedFunctionAnswersThroughItsPipe) {
  Child c = fork_call([](int fd) {
    const std::string a = "answer";
    if (::write(fd, a.data(), a.size()) != static_cast<ssize_t>(a.size())) return 9;
    return 5;
  });
  const ExitStatus s = c.wait();
  EXPECT_EQ(s.code, 5);
  EXPECT_EQ(c.output(), "answer");

  Child crash = fork_call([](int) -> int {
    ::signal(SIGABRT, SIG_DFL);
    std::abort();
  });
  EXPECT_EQ(crash.wait().signal, SIGABRT);

  Child thrower = fork_call([](int) -> int { throw std::runtime_error("x"); });
  EXPECT_EQ(thrower.wait().code, kExitInternal);
}

TEST(Process, ExecutablePathIsThisProgram) {
  const std::string p = executable_path();
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(std::filesystem::path(p).filename(), "test_core");
  EXPECT_TRUE(std::filesystem::exists(p));
}
