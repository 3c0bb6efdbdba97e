// Child processes without a shell: a case's `vibrobox run` with its output in a log file, and a
// command (sbatch, squeue, sacct) whose stdout and stderr are captured.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// Starts args[0] (an absolute path) with stdout and stderr into log, stdin from /dev/null;
// returns its pid, or -1 if it could not be started.
pid_t spawn_logged(const std::vector<std::string>& args, const std::filesystem::path& log);

// How a child ended, from waitpid's status: empty on success, else "exit code 3" or "killed by
// signal 9".
std::string exit_message(int wait_status);

// Waits for pid; returns empty on success, or a message ("exit code 3", "killed by signal 9").
std::string wait_child(pid_t pid);

struct CommandResult {
  int status = -1;  // the exit code; -1 if it could not start or was killed
  std::string out, err;
};

// Runs args[0], looked up on PATH, to its end and returns what it printed.
CommandResult run_command(const std::vector<std::string>& args);

// The full path of a program on PATH, or empty.
std::string find_on_path(const std::string& name);

}  // namespace app
