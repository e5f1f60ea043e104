// SPDX-License-Identifier: BSD-3-Clause
// One study of tubemap batch, run as a child process (`tubemap map ...` of this executable): a
// crash, a hang or an exhausted memory of one study is that study's failure, never the batch's.
#ifndef tubemapStudyProcess_h
#define tubemapStudyProcess_h

#include <string>
#include <vector>

#include <sys/types.h>

namespace tubemap
{
namespace cli
{
class StudyProcess
{
public:
  // Starts argv[0] with argv, stdin from /dev/null, stdout and stderr appended to `logPath`, in
  // its own process group (a terminal's Ctrl-C reaches the batch, which stops its children), and
  // terminated (SIGTERM) when the batch dies, even by SIGKILL (PR_SET_PDEATHSIG): a killed batch
  // leaves no orphan map running. `timeoutSeconds` <= 0: no limit. Throws std::runtime_error
  // when the process cannot be created.
  void Start(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds);
  // Non-blocking. True once the process has ended (then the outcome below is set). Past the
  // time limit it is sent SIGTERM (the map removes its staging folder), SIGKILL 10 s later.
  bool Poll();
  // Ends the process now (SIGTERM, then SIGKILL) and waits for it.
  void Stop();

  pid_t Pid() const { return this->Child; }
  double Seconds() const; // since Start, or the run's length once ended
  bool Running() const { return this->Child > 0 && !this->Ended; }

  bool Exited = false;  // ended by exit(); ExitCode holds its code
  int ExitCode = -1;
  int Signal = 0;       // the signal that killed it, 0: none
  bool TimedOut = false;

private:
  pid_t Child = -1;
  bool Ended = false;
  double Started = 0, Finished = 0, TermSent = 0, Timeout = 0;
};
}
}

#endif
