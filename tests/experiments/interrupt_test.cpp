// SIGTERM and SIGINT during `stepwise simulate` and `stepwise report`: the
// program ends by that signal (the shell sees 128 + signal), says so, and
// leaves every output file either complete or absent: no temporary file, no
// truncated CSV.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "run_stepwise.hpp"

using namespace stepwise::testing;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string scenes = std::string(STEPWISE_SOURCE_DIR) + "/experiments/scenes/";

// Files in `folder` whose names start with `prefix` (the output folder may not exist)
std::vector<fs::path> files_starting(const fs::path& folder, const std::string& prefix) {
  std::vector<fs::path> found;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (it->path().filename().string().starts_with(prefix)) found.push_back(it->path());
  return found;
}

// Waits until the run has started writing its trajectory (a temporary file with data)
bool wait_for_partial_trajectory(const fs::path& out) {
  for (int tries = 0; tries < 6000; ++tries) {
    for (const fs::path& p : files_starting(out, ".trajectory.csv.tmp-")) {
      std::error_code error;
      if (fs::file_size(p, error) > 0 && !error) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::size_t line_count(const fs::path& path) {
  std::ifstream in(path);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

// The number after "key": in summary.json
std::size_t summary_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stoul(json.substr(at + key.size() + 4));
}

// Either nothing at all, or all three files complete: summary.json whole, and
// as many trajectory and energy rows as it says frames were written
void check_complete_or_absent(const fs::path& out) {
  CHECK(files_starting(out, ".").empty());  // no temporary file left
  if (!fs::exists(out / "summary.json")) {
    CHECK_FALSE(fs::exists(out / "trajectory.csv"));
    CHECK_FALSE(fs::exists(out / "energy.csv"));
    return;
  }
  const std::string summary = read_text(out / "summary.json");
  REQUIRE(summary.ends_with("}\n"));
  const std::size_t frames = summary_number(summary, "frames");
  const std::size_t particles = summary_number(summary, "particles");
  CHECK(line_count(out / "energy.csv") == 1 + frames);
  CHECK(line_count(out / "trajectory.csv") == 1 + frames * particles);
}

// A cloth simulated for far longer than any test waits
std::vector<std::string> long_run(const fs::path& out) {
  return {"simulate", scenes + "cloth.toml", "--until", "100000", "--output-every", "20",
          "--out",    out.string()};
}

}  // namespace

TEST_CASE(
    "SIGTERM, Ctrl-C (SIGINT), SIGHUP or SIGQUIT during a simulation removes its unfinished "
    "files and ends the program by that signal",
    "[unit][cli][interrupt]") {
  const int signal_number = GENERATE(SIGTERM, SIGINT, SIGHUP, SIGQUIT);
  const bool folder_existed = GENERATE(false, true);
  const fs::path folder = scratch("signal-" + std::to_string(signal_number));
  const fs::path out = folder / "out", errors = folder / "errors";
  if (folder_existed) fs::create_directories(out);
  const pid_t child = start_stepwise(long_run(out), errors);
  REQUIRE(wait_for_partial_trajectory(out));
  ::kill(child, signal_number);
  const Ended ended = wait_for(child);
  INFO("signal " << signal_number << (folder_existed ? ", into a folder that existed" : ""));
  CHECK(ended.signal == signal_number);  // the shell shows 128 + signal: 143, 130
  CHECK_THAT(read_text(errors), Contains(signal_number == SIGTERM  ? "terminated (SIGTERM)"
                                         : signal_number == SIGINT ? "interrupted (SIGINT)"
                                         : signal_number == SIGHUP ? "hung up (SIGHUP)"
                                                                   : "quit (SIGQUIT)"));
  CHECK_THAT(read_text(errors), Contains("unfinished output files removed"));
  // A folder made for this run goes too; one that existed stays, empty
  if (folder_existed)
    CHECK(fs::is_empty(out));
  else
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("an interrupt removes the temporaries of a folder whose path is longer than PATH_MAX",
          "[unit][cli][interrupt]") {
  // The handler removes entries by folder descriptor and name: a 4062-character
  // --out made its absolute temporary paths too long to remove.  Here the
  // folder's path is 4080 characters, its temporaries' over 4096
  const fs::path folder = scratch("long-path");
  fs::path out = folder;
  while (out.string().size() + 201 < 4080) out /= std::string(200, 'd');
  out /= std::string(4080 - out.string().size() - 1, 'e');
  REQUIRE(out.string().size() == 4080);
  const pid_t child = start_stepwise(long_run(out), folder / "errors");
  bool writing = false;
  for (int tries = 0; tries < 6000 && !writing; ++tries) {
    writing = !files_starting(out, ".trajectory.csv.tmp-").empty();
    if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(writing);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(child, SIGTERM);
  CHECK(wait_for(child).signal == SIGTERM);
  // Its temporaries went, and with them every folder made for them
  CHECK_FALSE(fs::exists(folder / std::string(200, 'd')));
}

TEST_CASE("a simulation terminated at any moment leaves its files complete or absent",
          "[unit][cli][interrupt]") {
  // Signals sent from before the first frame to after the commit: whatever the
  // moment, no output is truncated
  const fs::path folder = scratch("any-moment");
  const int delay_ms = GENERATE(0, 5, 20, 50, 100, 200, 400, 800);
  const fs::path out = folder / ("out-" + std::to_string(delay_ms));
  const pid_t child =
      start_stepwise({"simulate", scenes + "pendulum.toml", "--dt", "1e-5", "--until", "20",
                      "--output-every", "500", "--out", out.string()},
                     folder / "errors");
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(child, SIGTERM);
  const Ended ended = wait_for(child);
  INFO("SIGTERM after " << delay_ms << " ms");
  CHECK(((ended.exited && ended.status == 0) || ended.signal == SIGTERM));
  check_complete_or_absent(out);
}

namespace {

// The pid of a child process of `parent` whose command line contains `word`, or 0
pid_t child_running(pid_t parent, const std::string& word) {
  std::error_code error;
  for (fs::directory_iterator it("/proc", error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    // /proc/PID/stat: "pid (comm) state ppid ..."; comm may hold spaces, so read after ')'
    const std::string stat = read_text(it->path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != parent)
      continue;
    std::string command = read_text(it->path() / "cmdline");
    std::replace(command.begin(), command.end(), '\0', ' ');
    if (command.find(word) != std::string::npos) return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

}  // namespace

TEST_CASE(
    "SIGTERM during the figures of `stepwise report` ends the renderer too and leaves "
    "no temporary file",
    "[unit][cli][interrupt][report]") {
  const fs::path folder = scratch("report-signal");
  const fs::path out = folder / "out";
  const pid_t stepwise =
      start_stepwise({"report", "--quick", "--out", out.string()}, folder / "errors");
  // The experiments run first (seconds); then the renderer starts and writes figures
  pid_t renderer = 0;
  for (int tries = 0; tries < 12000 && renderer == 0; ++tries) {
    renderer = child_running(stepwise, "make_figures.py");
    if (renderer == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (renderer == 0) {  // no Python with matplotlib: nothing to interrupt
    ::kill(stepwise, SIGTERM);
    wait_for(stepwise);
    WARN("no figure renderer started (no Python with matplotlib): nothing to check");
    return;
  }
  // Into the rendering: wait for its first figure file
  for (int tries = 0; tries < 6000 && files_starting(out / "figures", "convergence").empty();
       ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(stepwise, SIGTERM);
  const Ended ended = wait_for(stepwise);
  CHECK(ended.signal == SIGTERM);
  CHECK_THAT(read_text(folder / "errors"), Contains("terminated (SIGTERM)"));
  // The handler passed the signal on and reaped the renderer: it is gone
  CHECK_FALSE(fs::exists("/proc/" + std::to_string(renderer)));
  // Should a temporary stay, stderr tells whether the renderer removed its
  // files ("ended by SIGTERM; unfinished files removed") or was killed
  // after its 2 s (one CI-like run left .convergence-global-kepler.svg.tmp-*)
  INFO("stderr: " << read_text(folder / "errors"));
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    INFO(entry.path());
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
  }
}

TEST_CASE("a second run into a folder another run is writing is refused at once",
          "[unit][cli][interrupt]") {
  // Two simulate runs into one --out mixed their files (summary.json from one,
  // player.html from the other)
  const fs::path folder = scratch("second-run");
  const fs::path out = folder / "out";
  const pid_t first = start_stepwise(long_run(out), folder / "errors");
  REQUIRE(wait_for_partial_trajectory(out));
  const Run second = run_stepwise({"simulate", scenes + "pendulum.toml", "--out", out.string()});
  CHECK(second.ended.status == 2);
  CHECK_THAT(second.errors, Contains("is being written by another run"));
  ::kill(first, SIGTERM);
  wait_for(first);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE(
    "`stepwise report` killed with SIGKILL takes its figure renderer with it, before it commits",
    "[unit][cli][interrupt][report]") {
  // No handler runs on SIGKILL: the renderer asked the kernel for SIGTERM when
  // its parent dies (PR_SET_PDEATHSIG), and commits nothing once it has
  const fs::path folder = scratch("report-kill");
  const fs::path out = folder / "out";
  const pid_t stepwise =
      start_stepwise({"report", "--quick", "--out", out.string()}, folder / "errors");
  pid_t renderer = 0;
  for (int tries = 0; tries < 12000 && renderer == 0; ++tries) {
    renderer = child_running(stepwise, "make_figures.py");
    if (renderer == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (renderer == 0) {
    ::kill(stepwise, SIGKILL);
    wait_for(stepwise);
    WARN("no figure renderer started (no Python with matplotlib): nothing to check");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into its imports or figures
  ::kill(stepwise, SIGKILL);
  CHECK(wait_for(stepwise).signal == SIGKILL);
  // The renderer ends (reparented, then terminated) within a few seconds
  bool gone = false;
  for (int tries = 0; tries < 1000 && !gone; ++tries) {
    const std::string stat = read_text("/proc/" + std::to_string(renderer) + "/stat");
    gone = stat.empty() || stat.find(") Z") != std::string::npos;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(gone);
  CHECK_FALSE(fs::exists(out / "index.html"));
}

TEST_CASE("report takes a folder whose name is not UTF-8 or looks like an option",
          "[cli][report]") {
  // A byte 0xff in --out ended report with a Python UnicodeDecodeError;
  // --out=--help handed --help to Python, which printed its usage and wrote nothing
  const fs::path out = scratch("report-names") / "--help\xff";
  const Run run = run_stepwise({"report", "--quick", "--quiet", "--out=" + out.string()});
  CHECK(run.ended.status == 0);
  CHECK(fs::exists(out / "index.html") == fs::exists("/usr/bin/python3"));
}
