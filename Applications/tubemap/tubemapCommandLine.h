// SPDX-License-Identifier: BSD-3-Clause
// Small helpers shared by the tubemap command-line tool's commands: option parsing, one-line
// error reporting, progress display, and atomic output files.
//
// Why our own option parser and not CLI11 (libcli11-dev 2.1.2, evaluated 2026-12-24): the
// parser proper is Arguments::Parse and the storage behind it, about 80 of this unit's 480 lines
// (the rest, VTK's output window, progress, folders and atomic files, CLI11 does not do). CLI11
// would replace those lines but not the typed getters, whose messages ("option '--resolution' must
// be in [16, 16384], got 5") the tests and the catalogue rely on, nor the hand-written help; and it
// changes what users see and the exit codes the tests check: an unknown option reads "The following
// argument was not expected: --frobnicate" (ours: "unknown option '--frobnicate'"), its exit
// codes are its own (109 for that, 114 for a missing value; ours: 2), "--quiet=1" is accepted
// (ours: "takes no value"), a repeated option is refused (ours: the last wins). Cost measured on
// a 15-line program with five options: 6.4 s of compiler CPU against 0.55 s for the same
// program with a hand-written loop, and a 301 KB binary against 19 KB (g++ 12, -O2). Kept ours.
#ifndef tubemapCommandLine_h
#define tubemapCommandLine_h

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;

namespace tubemap
{
namespace cli
{
// Exit codes, documented in `tubemap --help`.
enum ExitCode
{
  ExitOk = 0,
  ExitFailure = 1,   // the computation failed (the message says which stage and why)
  ExitUsage = 2,     // bad command line (unknown option, missing or malformed value)
  ExitBadInput = 3,  // an input file or folder is missing or unusable
  ExitDefectiveMap = 4, // the map was written but has defects (report.json "valid": false)
};

// A usage error: reported as one line and exit code 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
// An input error: reported as one line and exit code 3.
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// Parses "--name value" and "--flag" options. Options must be declared before Parse().
class Arguments
{
public:
  void AddOption(const std::string& name, const std::string& defaultValue = std::string());
  void AddFlag(const std::string& name);
  // A table of options in one string: names separated by spaces, each "name" (no default) or
  // "name=default" (a default holds no space), e.g. "out fov=90 threads=0".
  void AddOptions(const std::string& table);
  // Flags named in one string, separated by spaces: "quiet no-render".
  void AddFlags(const std::string& names);
  // Throws UsageError for an unknown option, a missing value or a stray positional argument.
  void Parse(const std::vector<std::string>& args);

  bool Has(const std::string& name) const; // given on the command line
  bool Flag(const std::string& name) const;
  std::string String(const std::string& name) const;
  // Typed getters throw UsageError naming the option when the value does not parse or is out
  // of [lo, hi].
  double Double(const std::string& name, double lo, double hi) const;
  long long Integer(const std::string& name, long long lo, long long hi) const;
  std::vector<double> DoubleList(const std::string& name, double lo, double hi) const;
  // The declared options, sorted, and whether one is a flag (tubemap batch's manifest columns).
  std::vector<std::string> Names() const;
  bool IsFlagOption(const std::string& name) const;

private:
  std::map<std::string, std::string> Values;
  std::map<std::string, bool> IsFlag;
  std::map<std::string, bool> Given;
};

// Routes VTK's error and warning text away from the terminal and keeps the last error, so that
// the tool can print exactly one line for a failure. Install once at start-up.
void InstallQuietOutputWindow();
// The last VTK error message (without file/line and object prefixes), or empty.
std::string LastVTKError();
void ClearVTKError();

// One line "tubemap: warning: <text>" on stderr, quiet or not: a result that is valid but not
// what the user may think it is (part of the colon mapped, a low-confidence registration).
void PrintWarning(const std::string& text);

// Shows progress of `algorithm` as a bar on a terminal ("stage  42%  3.1 s"), as plain lines
// otherwise, or not at all when quiet.
class Progress
{
public:
  explicit Progress(bool quiet);
  ~Progress();
  // Watches an algorithm's ProgressEvent under the given stage name.
  void Watch(vtkAlgorithm* algorithm, const std::string& stage);
  void Report(const std::string& stage, double fraction);
  void Finish(const std::string& stage);

private:
  bool Quiet;
  bool Terminal;
  double Start;
  int LastPercent = -1;
  std::string LastStage;
};

// Creates a folder (and its parents); throws InputError when that is impossible. The folders
// it made are appended to `created` (outermost first) as they are made, also when it throws.
void MakeDirectories(const std::string& path, std::vector<std::string>* created = nullptr);
// Checks, creating nothing, that `path` can be made the output folder and written: no
// existing component of it is a file or a symbolic link to anything but an existing folder
// (a dangling link is named as such), and the deepest existing one is writable. Throws
// InputError (exit 3) otherwise. Called before any computation, so a run that could not save
// its result is refused at once instead of failing at the end.
void CheckOutputFolder(const std::string& path);
// Writes a file through a temporary name and renames it when complete, so a failure never
// leaves a partial file under the final name.
void WriteFileAtomically(const std::string& path, const std::string& contents);
// Path of a temporary sibling for `path`, to be renamed with CommitFile.
std::string TemporaryName(const std::string& path);
void CommitFile(const std::string& temporary, const std::string& path);
}
}

#endif
