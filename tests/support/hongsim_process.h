#pragma once
// Tests that drive the `hongsim` executable as a user would (kill it, watch its memory): a path
// into the source tree, and the executable started with arguments.
#include <fcntl.h>
#include <spawn.h>
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace hongsim::testing_support {

inline std::string source_path(const std::string& rel) { return (std::filesystem::path(HONGSIM_SOURCE_DIR) / rel).string(); }

// Starts HONGSIM_EXECUTABLE with `args` (its stdout to /dev/null if `discard_stdout`, its
// stderr into `stderr_file` if given); the pid, or -1 if it could not be started.
inline pid_t spawn_hongsim(const std::vector<std::string>& args, bool discard_stdout,
                           const std::filesystem::path& stderr_file = {}) {
  std::vector<std::string> a = {HONGSIM_EXECUTABLE};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& x : a) argv.push_back(x.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (discard_stdout) posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (!stderr_file.empty()) posix_spawn_file_actions_addopen(&fa, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, HONGSIM_EXECUTABLE, &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

}  // namespace hongsim::testing_support
