// The child-process helper of the external planners (experiments/external/child_process.hpp):
// large input and output served together without deadlock, the stderr tail, exit statuses and
// signals, the time limit (SIGTERM, then SIGKILL for a group deaf to it), a grandchild killed when
// the command exits, the stdout cap, a child that ignores its input, no shell, no zombie.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "experiments/external/child_process.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using vigil::process::ChildOptions;
using vigil::process::ChildResult;
using vigil::process::run_child;

// The Debian python3 that scripts/setup installs, when present (a version manager's shim on PATH
// can take a second per start).
const std::string kPython = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("vigil_child_process_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Whether `pid` is gone or a zombie (someone else's to reap), waiting up to a few seconds.
bool process_ended(pid_t pid) {
  for (int i = 0; i < 100; ++i) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (!stat) return true;
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z') return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(ChildProcess, LargeInputAndOutputAtOnceDoNotDeadlock) {
  // 8 MiB through cat: it writes while we still write, far beyond any pipe buffer.
  std::string input;
  for (int i = 0; input.size() < (8u << 20); ++i) input += std::to_string(i) + "\n";
  const auto r = run_child({"cat"}, input);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.out, input);
  EXPECT_FALSE(r.stdin_refused);
}

TEST(ChildProcess, KeepsTheTailOfStandardErrorAndAllOfStandardOutput) {
  // 200 kB on each stream (three pipe buffers), interleaved; only the last 1000 bytes of stderr are kept.
  ChildOptions options;
  options.stderr_tail = 1000;
  const auto r = run_child({kPython, "-c",
                            "import sys\n"
                            "for i in range(20000):\n"
                            "    sys.stdout.write('%09d\\n' % i); sys.stderr.write('%09d\\n' % i)\n"},
                           "", options);
  ASSERT_TRUE(r.ok()) << vigil::process::describe_end(r, options);
  EXPECT_EQ(r.out.size(), 200000u);
  EXPECT_EQ(r.err_bytes, 200000u);
  ASSERT_EQ(r.err_tail.size(), 1000u);
  std::string expected;
  for (int i = 19900; i < 20000; ++i) {
    char line[16];
    std::snprintf(line, sizeof line, "%09d\n", i);
    expected += line;
  }
  EXPECT_EQ(r.err_tail, expected);
}

TEST(ChildProcess, ExitStatusAndSignal) {
  const auto exited = run_child({"sh", "-c", "echo bye >&2; exit 3"}, "");
  EXPECT_EQ(exited.end, ChildResult::End::exited);
  EXPECT_EQ(exited.exit_status, 3);
  EXPECT_EQ(exited.err_tail, "bye\n");
  EXPECT_EQ(vigil::process::describe_end(exited, {}), "exited with status 3");

  const auto killed = run_child({"sh", "-c", "kill -9 $$"}, "");
  EXPECT_EQ(killed.end, ChildResult::End::signaled);
  EXPECT_EQ(killed.signal, SIGKILL);
  EXPECT_NE(vigil::process::describe_end(killed, {}).find("killed by signal 9"), std::string::npos);
}

TEST(ChildProcess, TimeoutEndsAGroupDeafToSigtermWithSigkill) {
  ChildOptions options;
  // The limit must leave sh time to set its trap first (else SIGTERM ends sh, and the test fails
  // for the machine's load, not the code): 1.5 s, where sh takes milliseconds.
  options.timeout_s = 1.5;
  options.kill_grace_s = 0.3;
  // sh and its sleep both ignore SIGTERM; sleep's pid comes out first.
  const auto r = run_child({"sh", "-c", "trap '' TERM; sleep 60 & echo $!; wait"}, "", options);
  EXPECT_EQ(r.end, ChildResult::End::timed_out);
  EXPECT_EQ(r.signal, SIGKILL);
  const pid_t grandchild = std::stoi(r.out);
  EXPECT_TRUE(process_ended(grandchild)) << "sleep " << grandchild << " outlived the time limit";
  EXPECT_NE(vigil::process::describe_end(r, options).find("timed out after 1.5 s"), std::string::npos);
}

TEST(ChildProcess, SigtermSufficesForAnOrdinaryProcess) {
  ChildOptions options;
  options.timeout_s = 0.2;
  options.kill_grace_s = 30;  // never reached: sleep dies of SIGTERM
  const auto r = run_child({"sleep", "60"}, "", options);
  EXPECT_EQ(r.end, ChildResult::End::timed_out);
  EXPECT_EQ(r.signal, SIGTERM);
}

TEST(ChildProcess, AGrandchildLeftRunningIsKilledWhenTheCommandExits) {
  // The grandchild keeps stdout open; the call must still return, and the grandchild be gone.
  const auto r = run_child({"sh", "-c", "sleep 60 & echo $!"}, "");
  EXPECT_TRUE(r.ok());
  const pid_t grandchild = std::stoi(r.out);
  EXPECT_TRUE(process_ended(grandchild));
}

TEST(ChildProcess, StandardOutputIsCapped) {
  ChildOptions options;
  options.stdout_limit = 100000;
  const auto r = run_child({"yes"}, "", options);
  EXPECT_EQ(r.end, ChildResult::End::stdout_overflow);
  EXPECT_EQ(r.out.size(), 100000u);
  EXPECT_NE(vigil::process::describe_end(r, options).find("more than 100000 bytes"), std::string::npos);
}

TEST(ChildProcess, AChildThatIgnoresItsInputIsNoError) {
  const std::string input(4u << 20, 'x');
  const auto r = run_child({"true"}, input);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.stdin_refused);
  // Our SIGPIPE disposition is back to what it was (the default, in a test).
  struct sigaction now{};
  ::sigaction(SIGPIPE, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

TEST(ChildProcess, NoArgumentGoesThroughAShell) {
  const auto r = run_child({"printf", "%s|", "a b", "$HOME", "*", "'q'"}, "");
  EXPECT_EQ(r.out, "a b|$HOME|*|'q'|");
}

TEST(ChildProcess, ProgramsThatCannotRun) {
  EXPECT_THROW(run_child({"vigil-no-such-program-xyz"}, ""), vigil::process::ChildStartError);
  const auto plain = scratch() / "not-executable.sh";
  write(plain, "#!/bin/sh\nexit 0\n");
  fs::permissions(plain, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_THROW(run_child({plain.string()}, ""), vigil::process::ChildStartError);
  try {
    run_child({"/nonexistent/dir/prog"}, "");
    ADD_FAILURE() << "expected ChildStartError";
  } catch (const vigil::process::ChildStartError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/prog"), std::string::npos);
  }
}

TEST(ChildProcess, LeavesNoZombie) {
  run_child({"true"}, "");
  run_child({"sh", "-c", "exit 7"}, "");
  ChildOptions options;
  options.timeout_s = 0.1;
  run_child({"sleep", "30"}, "", options);
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(ChildProcess, SplitCommandLine) {
  using vigil::process::split_command_line;
  EXPECT_EQ(split_command_line("python3  x.py\t--fast"), (std::vector<std::string>{"python3", "x.py", "--fast"}));
  EXPECT_EQ(split_command_line("a 'b c' \"d \\\" e\" f\\ g ''"),
            (std::vector<std::string>{"a", "b c", "d \" e", "f g", ""}));
  EXPECT_EQ(split_command_line("  "), std::vector<std::string>{});
  EXPECT_THROW(split_command_line("a 'b"), std::invalid_argument);
  EXPECT_THROW(split_command_line("a \"b"), std::invalid_argument);
  EXPECT_THROW(split_command_line("a\\"), std::invalid_argument);
}

}  // namespace
