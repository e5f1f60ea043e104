// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapStudyProcess.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr double kKillGraceSeconds = 10.0;
}

void StudyProcess::Start(
  const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds)
{
  // Everything the child needs is prepared before fork(): after it, only async-signal-safe
  // calls (the parent may be an MPI process with threads).
  std::vector<char*> words;
  for (const std::string& a : argv)
  {
    words.push_back(const_cast<char*>(a.c_str()));
  }
  words.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
  {
    throw std::runtime_error(std::string("cannot start the study's process: ") + std::strerror(errno));
  }
  if (pid == 0)
  {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) // the batch died before prctl
    {
      _exit(127);
    }
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const int log = open(logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int nul = open("/dev/null", O_RDONLY);
    if (log < 0 || nul < 0)
    {
      _exit(126);
    }
    dup2(nul, STDIN_FILENO);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    // Only the three standard descriptors go on: the batch's lock and MPI's sockets do not.
    for (int fd = 3; fd < 1024; ++fd)
    {
      close(fd);
    }
    execv(words[0], words.data());
    const char msg[] = "tubemap: error: the study's process could not execute tubemap\n";
    (void)!write(STDERR_FILENO, msg, sizeof(msg) - 1);
    _exit(127);
  }
  this->Child = pid;
  this->Ended = false;
  this->Exited = false;
  this->ExitCode = -1;
  this->Signal = 0;
  this->TimedOut = false;
  this->Started = Now();
  this->TermSent = 0;
  this->Timeout = timeoutSeconds;
}

bool StudyProcess::Poll()
{
  if (this->Child <= 0 || this->Ended)
  {
    return this->Ended;
  }
  int status = 0;
  const pid_t r = waitpid(this->Child, &status, WNOHANG);
  if (r == this->Child)
  {
    this->Ended = true;
    this->Finished = Now();
    this->Exited = WIFEXITED(status);
    this->ExitCode = this->Exited ? WEXITSTATUS(status) : -1;
    this->Signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return true;
  }
  if (r < 0 && errno != EINTR)
  {
    // Not our child any more (cannot happen unless SIGCHLD is ignored): an ended study.
    this->Ended = true;
    this->Finished = Now();
    return true;
  }
  const double t = Now();
  if (this->Timeout > 0 && this->TermSent == 0 && t - this->Started > this->Timeout)
  {
    this->TimedOut = true;
    kill(this->Child, SIGTERM);
    this->TermSent = t;
  }
  else if (this->TermSent > 0 && t - this->TermSent > kKillGraceSeconds)
  {
    kill(this->Child, SIGKILL);
  }
  return false;
}

void StudyProcess::Stop()
{
  if (!this->Running())
  {
    return;
  }
  kill(this->Child, SIGTERM);
  this->TermSent = Now();
  while (!this->Poll())
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

double StudyProcess::Seconds() const
{
  return (this->Ended ? this->Finished : Now()) - this->Started;
}
}
}
