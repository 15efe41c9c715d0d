#include "XvfbServer.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <vector>

extern char** environ;

namespace hes_test {

std::unique_ptr<XvfbServer> XvfbServer::start(std::string& why, const std::string& screen) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) {
    why = std::string("pipe: ") + std::strerror(errno);
    return nullptr;
  }
  // Xvfb picks a free display and writes its number to -displayfd when it is ready.
  const std::string fd = std::to_string(pipeFds[1]);
  std::vector<std::string> args = {"Xvfb", "-displayfd", fd,    "-screen", "0",
                                   screen, "-nolisten",  "tcp", "-noreset"};
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "Xvfb", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  if (rc != 0) {
    close(pipeFds[0]);
    why = "Xvfb not started (" + std::string(std::strerror(rc)) + "; apt-get install xvfb)";
    return nullptr;
  }
  std::unique_ptr<XvfbServer> server(new XvfbServer());
  server->pid_ = pid;
  std::string number;
  pollfd wait{pipeFds[0], POLLIN, 0};
  while (poll(&wait, 1, 15000) > 0) {
    char c;
    if (read(pipeFds[0], &c, 1) != 1 || c == '\n') break;
    number += c;
  }
  close(pipeFds[0]);
  if (number.empty()) {
    why = "Xvfb did not report a display within 15 s";
    return nullptr;
  }
  server->display_ = ":" + number;
  return server;
}

XvfbServer::~XvfbServer() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
}

}  // namespace hes_test
