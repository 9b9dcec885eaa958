#include "figure_scripts.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <iostream>

#include "experiments/data_paths.hpp"
#include "experiments/output/interrupts.hpp"

extern char** environ;

namespace stepwise {

// Runs a program with arguments (no shell); its exit status, or -1.  SIGINT
// and SIGTERM reach it through our handler (interrupts.hpp): they are
// blocked from the spawn until the handler knows the child, and unblocked in
// the child.
int run_program(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  sigset_t interrupts, before, none;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  sigemptyset(&none);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  sigprocmask(SIG_BLOCK, &interrupts, &before);
  // The child knows its parent by pid, to end with it (report/atomic_files.py)
  std::vector<std::string> environment_text;
  for (char** e = environ; *e; ++e)
    if (!std::string(*e).starts_with("STEPWISE_PARENT_PID=")) environment_text.push_back(*e);
  environment_text.push_back("STEPWISE_PARENT_PID=" + std::to_string(::getpid()));
  std::vector<char*> environment;
  for (std::string& e : environment_text) environment.push_back(e.data());
  environment.push_back(nullptr);
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, argv[0], nullptr, &attributes, argv.data(), environment.data());
  posix_spawnattr_destroy(&attributes);
  if (spawned == 0) remember_child_for_interrupt(pid);
  sigprocmask(SIG_SETMASK, &before, nullptr);
  if (spawned != 0) return -1;
  int status = 0;
  const pid_t waited = waitpid(pid, &status, 0);
  remember_child_for_interrupt(0);
  if (waited < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string python_with_matplotlib() {
  const std::string python = STEPWISE_PYTHON;
  if (python.empty() || run_program({python, "-c", "import matplotlib"}) != 0) return "";
  return python;
}

int run_figure_script(const std::string& script, const std::vector<std::string>& arguments) {
  const std::string path = (report_directory() / script).string();
  const std::string python = python_with_matplotlib();
  std::string typed = path;
  for (const std::string& a : arguments) typed += " " + a;
  if (python.empty()) {
    std::cout << "figures: skipped, no Python with matplotlib was found. Install it with\n"
                 "  apt-get install python3-matplotlib\nthen render them with\n  /usr/bin/python3 "
              << typed << "\n";
    return -1;
  }
  std::vector<std::string> command = {python, path};
  command.insert(command.end(), arguments.begin(), arguments.end());
  return run_program(command);
}

}  // namespace stepwise
