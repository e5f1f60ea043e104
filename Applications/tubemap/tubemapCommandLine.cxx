// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapCommandLine.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
// A parsed number of option --name outside [lo, hi] is a usage error that says the range.
template <class T>
void CheckRange(const std::string& name, T v, T lo, T hi)
{
  if (v < lo || v > hi)
  {
    std::ostringstream msg;
    msg << "option '--" << name << "' must be in [" << lo << ", " << hi << "], got " << v;
    throw UsageError(msg.str());
  }
}
}

void Arguments::AddOption(const std::string& name, const std::string& defaultValue)
{
  this->Values[name] = defaultValue;
  this->IsFlag[name] = false;
}

void Arguments::AddFlag(const std::string& name)
{
  this->Values[name] = "0";
  this->IsFlag[name] = true;
}

void Arguments::AddOptions(const std::string& table)
{
  std::istringstream in(table);
  std::string entry;
  while (in >> entry)
  {
    const std::size_t eq = entry.find('=');
    this->AddOption(entry.substr(0, eq), eq == std::string::npos ? "" : entry.substr(eq + 1));
  }
}

void Arguments::AddFlags(const std::string& names)
{
  std::istringstream in(names);
  std::string name;
  while (in >> name)
  {
    this->AddFlag(name);
  }
}

void Arguments::Parse(const std::vector<std::string>& args)
{
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0)
    {
      throw UsageError("unexpected argument '" + a + "'");
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inlineValue = eq != std::string::npos;
    if (inlineValue)
    {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto it = this->IsFlag.find(name);
    if (it == this->IsFlag.end())
    {
      throw UsageError("unknown option '--" + name + "'");
    }
    if (it->second)
    {
      if (inlineValue)
      {
        throw UsageError("option '--" + name + "' takes no value");
      }
      this->Values[name] = "1";
    }
    else
    {
      if (!inlineValue)
      {
        if (i + 1 >= args.size())
        {
          throw UsageError("option '--" + name + "' needs a value");
        }
        value = args[++i];
      }
      this->Values[name] = value;
    }
    this->Given[name] = true;
  }
}

bool Arguments::Has(const std::string& name) const
{
  auto it = this->Given.find(name);
  return it != this->Given.end() && it->second;
}

bool Arguments::Flag(const std::string& name) const
{
  auto it = this->Values.find(name);
  return it != this->Values.end() && it->second == "1";
}

std::string Arguments::String(const std::string& name) const
{
  auto it = this->Values.find(name);
  return it == this->Values.end() ? std::string() : it->second;
}

double Arguments::Double(const std::string& name, double lo, double hi) const
{
  const std::string s = this->String(name);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
  {
    throw UsageError("option '--" + name + "' needs a number, got '" + s + "'");
  }
  CheckRange(name, v, lo, hi);
  return v;
}

long long Arguments::Integer(const std::string& name, long long lo, long long hi) const
{
  const std::string s = this->String(name);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0)
  {
    throw UsageError("option '--" + name + "' needs an integer, got '" + s + "'");
  }
  CheckRange(name, v, lo, hi);
  return v;
}

std::vector<double> Arguments::DoubleList(const std::string& name, double lo, double hi) const
{
  std::vector<double> out;
  const std::string s = this->String(name);
  if (s.empty() || s == "none")
  {
    return out;
  }
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
    {
      throw UsageError("option '--" + name + "' needs comma-separated numbers, got '" + s + "'");
    }
    if (v < lo || v > hi)
    {
      std::ostringstream msg;
      msg << "option '--" << name << "': each value must be in [" << lo << ", " << hi << "], got "
          << v;
      throw UsageError(msg.str());
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Arguments::Names() const
{
  std::vector<std::string> names;
  for (const auto& kv : this->IsFlag)
  {
    names.push_back(kv.first);
  }
  return names;
}

bool Arguments::IsFlagOption(const std::string& name) const
{
  auto it = this->IsFlag.find(name);
  return it != this->IsFlag.end() && it->second;
}

namespace
{
std::string& LastError()
{
  static std::string last;
  return last;
}

// The map command runs the surface and the centerline on two threads: both may report.
std::mutex& LastErrorMutex()
{
  static std::mutex m;
  return m;
}

// Keeps VTK's messages off the terminal: the tool reports failures itself in one line.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    // A failing filter's own message comes first; the executive then adds "Algorithm X
    // returned failure for request: <information dump>", which says less and must not
    // replace it.
    std::string message = Clean(text);
    std::lock_guard<std::mutex> lock(LastErrorMutex());
    const auto failure = message.find(" returned failure for request");
    if (failure != std::string::npos)
    {
      if (!LastError().empty())
      {
        return;
      }
      message = message.substr(0, failure) + " failed";
    }
    LastError() = message;
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char*) override {}

  // "ERROR: In file, line N\nvtkClass (0x...): message\n\n" -> "message".
  static std::string Clean(const char* text)
  {
    std::string s = text ? text : "";
    const auto nl = s.find('\n');
    if (s.rfind("ERROR: In ", 0) == 0 && nl != std::string::npos)
    {
      s = s.substr(nl + 1);
    }
    const auto obj = s.find("): ");
    if (s.rfind("vtk", 0) == 0 && obj != std::string::npos)
    {
      s = s.substr(obj + 3);
    }
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    {
      s.pop_back();
    }
    for (char& c : s)
    {
      if (c == '\n')
      {
        c = ' ';
      }
    }
    return s;
  }
};
vtkStandardNewMacro(QuietOutputWindow);

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}

void InstallQuietOutputWindow()
{
  // VTK 9 also logs errors through vtkLogger (loguru) straight to stderr; the tool reports them
  // itself, in one line.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<QuietOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

std::string LastVTKError()
{
  std::lock_guard<std::mutex> lock(LastErrorMutex());
  return LastError();
}

void ClearVTKError()
{
  std::lock_guard<std::mutex> lock(LastErrorMutex());
  LastError().clear();
}

void PrintWarning(const std::string& text)
{
  std::fprintf(stderr, "tubemap: warning: %s\n", text.c_str());
}

Progress::Progress(bool quiet)
  : Quiet(quiet)
  , Terminal(isatty(STDERR_FILENO) != 0)
  , Start(Now())
{
}

Progress::~Progress() = default;

void Progress::Watch(vtkAlgorithm* algorithm, const std::string& stage)
{
  if (this->Quiet || !algorithm)
  {
    return;
  }
  struct Client
  {
    Progress* Self;
    std::string Stage;
  };
  auto* client = new Client{ this, stage };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(client);
  cb->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void*) {
    auto* c = static_cast<Client*>(clientData);
    c->Self->Report(c->Stage, vtkAlgorithm::SafeDownCast(caller)->GetProgress());
  });
  cb->SetClientDataDeleteCallback([](void* clientData) { delete static_cast<Client*>(clientData); });
  algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
}

void Progress::Report(const std::string& stage, double fraction)
{
  if (this->Quiet)
  {
    return;
  }
  const int percent = static_cast<int>(std::floor(100.0 * std::min(1.0, std::max(0.0, fraction))));
  if (stage == this->LastStage && percent < this->LastPercent)
  {
    // A reader reports its header scan in RequestInformation, then the executive restarts the
    // progress at 0 for RequestData: the bar never moves backwards within a stage.
    return;
  }
  const double elapsed = Now() - this->Start;
  if (this->Terminal)
  {
    if (percent == this->LastPercent && stage == this->LastStage)
    {
      return;
    }
    const int width = 30;
    const int filled = percent * width / 100;
    std::fprintf(stderr, "\r%-22.22s [%s%s] %3d%%  %6.1f s", stage.c_str(),
      std::string(static_cast<size_t>(filled), '#').c_str(),
      std::string(static_cast<size_t>(width - filled), '.').c_str(), percent, elapsed);
    std::fflush(stderr);
  }
  else if (stage != this->LastStage || percent / 25 != this->LastPercent / 25)
  {
    std::fprintf(stderr, "%s: %d%% (%.1f s)\n", stage.c_str(), percent, elapsed);
  }
  this->LastPercent = percent;
  this->LastStage = stage;
}

void Progress::Finish(const std::string& stage)
{
  if (this->Quiet)
  {
    return;
  }
  this->Report(stage, 1.0);
  if (this->Terminal)
  {
    std::fprintf(stderr, "\n");
  }
  this->LastPercent = -1;
  this->LastStage.clear();
}

void MakeDirectories(const std::string& path, std::vector<std::string>* created)
{
  if (path.empty())
  {
    throw InputError("no output folder given");
  }
  std::string partial;
  std::stringstream ss(path);
  std::string part;
  if (path[0] == '/')
  {
    partial = "/";
  }
  while (std::getline(ss, part, '/'))
  {
    if (part.empty())
    {
      continue;
    }
    partial += part + "/";
    struct stat st;
    if (stat(partial.c_str(), &st) == 0)
    {
      if (!S_ISDIR(st.st_mode))
      {
        throw InputError("'" + partial + "' exists and is not a folder");
      }
      continue;
    }
    if (mkdir(partial.c_str(), 0755) == 0)
    {
      if (created)
      {
        created->push_back(partial);
      }
    }
    else if (errno != EEXIST)
    {
      throw InputError("cannot create folder '" + partial + "': " + std::strerror(errno));
    }
  }
}

void CheckOutputFolder(const std::string& path)
{
  if (path.empty())
  {
    throw InputError("no output folder given");
  }
  // Walk the components: every existing one must be a folder; the deepest existing one must
  // be writable, to create the missing rest or, when the folder exists, the files in it.
  std::string partial = path[0] == '/' ? "/" : "";
  std::string deepest = path[0] == '/' ? "/" : ".";
  bool missing = false;
  std::stringstream ss(path);
  std::string part;
  while (!missing && std::getline(ss, part, '/'))
  {
    if (part.empty())
    {
      continue;
    }
    partial += part;
    struct stat st;
    const bool link = lstat(partial.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
    if (link && stat(partial.c_str(), &st) != 0)
    {
      // A dangling link would pass as "missing" and fail only when the files are moved in.
      const int e = errno;
      char target[4096];
      const ssize_t n = readlink(partial.c_str(), target, sizeof(target) - 1);
      target[n > 0 ? n : 0] = '\0';
      throw InputError("cannot use output folder '" + path + "': '" + partial +
        "' is a symbolic link to '" + target + "', which " +
        (e == ENOENT ? std::string("does not exist") : "cannot be followed (" + std::string(std::strerror(e)) + ")"));
    }
    if (stat(partial.c_str(), &st) == 0)
    {
      if (!S_ISDIR(st.st_mode))
      {
        throw InputError("cannot use output folder '" + path + "': '" + partial +
          (link ? "' is a symbolic link to something that is not a folder"
                : "' exists and is not a folder"));
      }
      deepest = partial;
    }
    else if (errno == ENOENT)
    {
      missing = true;
    }
    else
    {
      throw InputError("cannot use output folder '" + path + "': cannot look at '" + partial +
        "' (" + std::strerror(errno) + ")");
    }
    partial += "/";
  }
  if (access(deepest.c_str(), W_OK | X_OK) != 0)
  {
    throw InputError(missing
        ? "cannot create output folder '" + path + "': '" + deepest + "' is not writable"
        : "cannot write into output folder '" + path + "': it is not writable");
  }
}

std::string TemporaryName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  // Keep the extension last: VTK's writers choose nothing by it, but people and tools do.
  return dir + ".part-" + base;
}

void CommitFile(const std::string& temporary, const std::string& path)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot move the finished file into place as '" + path + "'");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& contents)
{
  const std::string tmp = TemporaryName(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << contents;
    if (!out.good())
    {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + path + "'");
    }
  }
  CommitFile(tmp, path);
}
}
}
