// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapOutputTransaction.h"

#include "tubemapCommandLine.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
// What the signal handler removes, kept in fixed storage because the handler may only call
// async-signal-safe functions (unlink, rmdir, write, _exit): no allocation, no locks.
constexpr int kMaxPaths = 40;
constexpr std::size_t kPathBytes = 4096;
char gFiles[kMaxPaths][kPathBytes];
std::atomic<int> gFileCount{ 0 };
char gFolders[kMaxPaths][kPathBytes]; // removed innermost (last registered) first
std::atomic<int> gFolderCount{ 0 };
// 0: no transaction; 1: staging (a signal removes the registered paths and exits);
// 2: committing (a signal waits for the renames to finish or be undone).
std::atomic<int> gPhase{ 0 };
std::atomic<int> gPendingSignal{ 0 };
std::atomic<bool> gTerminal{ false };
constexpr int kSignals[] = { SIGINT, SIGTERM, SIGHUP };
struct sigaction gPrevious[sizeof(kSignals) / sizeof(kSignals[0])];
bool gInstance = false;

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

bool Register(char (*table)[kPathBytes], std::atomic<int>& count, const std::string& path)
{
  const int n = count.load();
  if (n >= kMaxPaths || path.size() + 1 > kPathBytes)
  {
    return false;
  }
  std::memcpy(table[n], path.c_str(), path.size() + 1);
  count.store(n + 1); // after the bytes: the handler never sees a half-written path
  return true;
}

void RemoveRegistered()
{
  for (int i = 0; i < gFileCount.load(); ++i)
  {
    unlink(gFiles[i]);
  }
  for (int i = gFolderCount.load() - 1; i >= 0; --i)
  {
    rmdir(gFolders[i]); // only ever removes an empty folder: nothing of the user's goes
  }
}

void Say(const char* text)
{
  std::size_t n = 0;
  while (text[n])
  {
    ++n;
  }
  while (n > 0)
  {
    const ssize_t w = write(STDERR_FILENO, text, n);
    if (w <= 0 && errno != EINTR)
    {
      return;
    }
    if (w > 0)
    {
      text += w;
      n -= static_cast<std::size_t>(w);
    }
  }
}

[[noreturn]] void ExitOnSignal(int sig, bool complete)
{
  if (gTerminal.load())
  {
    Say("\n"); // the progress bar leaves its line open
  }
  Say("tubemap: error: interrupted by ");
  Say(sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "a signal");
  Say(complete ? "; the outputs were complete and are in place\n"
               : "; the output folder is left as it was\n");
  _exit(128 + sig);
}

extern "C" void OnTerminatingSignal(int sig)
{
  if (gPhase.load() == 2)
  {
    gPendingSignal.store(sig);
    return;
  }
  if (gPhase.load() == 1)
  {
    RemoveRegistered();
  }
  ExitOnSignal(sig, false);
}

void InstallHandlers()
{
  gTerminal.store(isatty(STDERR_FILENO) != 0);
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = OnTerminatingSignal;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals)
  {
    sigaddset(&sa.sa_mask, s); // one handler at a time
  }
  sa.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < sizeof(kSignals) / sizeof(kSignals[0]); ++i)
  {
    sigaction(kSignals[i], nullptr, &gPrevious[i]);
    // An ignored signal stays ignored: `nohup tubemap ...` must survive the hangup, a
    // background job the terminal's interrupt.
    if (gPrevious[i].sa_handler != SIG_IGN)
    {
      sigaction(kSignals[i], &sa, nullptr);
    }
  }
  // A file size limit (RLIMIT_FSIZE) would otherwise kill the process in the middle of a
  // write; ignored, the write fails with EFBIG and is reported like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
}

void RestoreHandlers()
{
  for (std::size_t i = 0; i < sizeof(kSignals) / sizeof(kSignals[0]); ++i)
  {
    sigaction(kSignals[i], &gPrevious[i], nullptr);
  }
}

std::string Reason(int error)
{
  return std::strerror(error);
}

bool IsFolder(const std::string& path) // lstat: a symbolic link is not a folder in the way
{
  struct stat st;
  return lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool Exists(const std::string& path)
{
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

const char* const kStagingPrefix = ".tubemap-staging-";
const char* const kBackupPrefix = ".replaced-";
}

OutputTransaction::OutputTransaction(const std::string& folder, const std::vector<std::string>& names)
{
  if (gInstance)
  {
    throw std::logic_error("one OutputTransaction per process");
  }
  gInstance = true;
  try
  {
    this->Open(folder, names);
  }
  catch (...)
  {
    this->Cleanup();
    gInstance = false;
    throw;
  }
}

OutputTransaction::~OutputTransaction()
{
  this->Cleanup();
  gInstance = false;
}

std::string OutputTransaction::FinalPath(const std::string& name) const
{
  return this->Out + "/" + name;
}

std::string OutputTransaction::StagedPath(const std::string& name) const
{
  return this->Staging + "/" + name;
}

std::string OutputTransaction::BackupPath(const std::string& name) const
{
  return this->Staging + "/" + kBackupPrefix + name;
}

void OutputTransaction::Open(const std::string& folder, const std::vector<std::string>& names)
{
  this->Out = folder;
  while (this->Out.size() > 1 && this->Out.back() == '/')
  {
    this->Out.pop_back();
  }
  this->Names = names;
  this->Staged.assign(names.size(), false);
  // Refusals that need no change on disk come first.
  CheckOutputFolder(this->Out);
  for (const std::string& name : names)
  {
    if (IsFolder(this->FinalPath(name)))
    {
      throw InputError("cannot write '" + this->FinalPath(name) +
        "': a folder of that name is in the way");
    }
  }
  InstallHandlers();
  gPhase.store(1);
  auto registerPath = [](char(*table)[kPathBytes], std::atomic<int>& count, const std::string& p) {
    if (!Register(table, count, p))
    {
      throw InputError("output path '" + p + "' is too long");
    }
  };
  std::vector<std::string> created;
  try
  {
    MakeDirectories(this->Out, &created);
  }
  catch (...)
  {
    this->CreatedFolders = created;
    throw;
  }
  this->CreatedFolders = created;
  for (const std::string& c : created)
  {
    registerPath(gFolders, gFolderCount, c);
  }
  this->Lock();
  this->RemoveStaleStaging();
  this->Staging = this->Out + "/" + kStagingPrefix + std::to_string(getpid());
  for (const std::string& name : names)
  {
    registerPath(gFiles, gFileCount, this->StagedPath(name));
    registerPath(gFiles, gFileCount, this->BackupPath(name));
  }
  registerPath(gFolders, gFolderCount, this->Staging);
  if (mkdir(this->Staging.c_str(), 0700) != 0)
  {
    const int e = errno;
    throw InputError("cannot write into output folder '" + this->Out +
      "': creating its staging folder: " + Reason(e));
  }
}

void OutputTransaction::Lock()
{
  for (int attempt = 0;; ++attempt)
  {
    const int fd = open(this->Out.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
    {
      throw InputError("cannot open output folder '" + this->Out + "': " + Reason(errno));
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0)
    {
      const int e = errno;
      if (e == EWOULDBLOCK)
      {
        close(fd);
        throw InputError("output folder '" + this->Out +
          "' is in use by another tubemap run (it is locked); wait for that run to end or "
          "choose another --out");
      }
      if (e == ENOLCK || e == EOPNOTSUPP || e == EINVAL || e == EBADF)
      {
        // A file system without locks (some network mounts; NFS emulates flock with byte-range
        // locks, which a folder opened for reading cannot take): run unlocked rather than
        // refuse.
        this->LockDescriptor = fd;
        return;
      }
      close(fd);
      throw InputError("cannot lock output folder '" + this->Out + "': " + Reason(e));
    }
    // The folder may have been removed (by the run that held the lock, undoing its own
    // creation) and made again between open and flock: the lock must be on the folder that
    // the path names now.
    struct stat locked, named;
    if (fstat(fd, &locked) == 0 && stat(this->Out.c_str(), &named) == 0 &&
      locked.st_dev == named.st_dev && locked.st_ino == named.st_ino)
    {
      this->LockDescriptor = fd;
      return;
    }
    close(fd);
    if (attempt == 2)
    {
      throw InputError("output folder '" + this->Out + "' kept changing while it was being locked");
    }
  }
}

void OutputTransaction::RemoveStaleStaging()
{
  // Under the lock no other run is writing here: a staging folder left behind can only be
  // that of a run killed without a chance to clean up (SIGKILL, power loss).
  DIR* d = opendir(this->Out.c_str());
  if (!d)
  {
    throw InputError("cannot list output folder '" + this->Out + "': " + Reason(errno));
  }
  std::vector<std::string> stale;
  while (dirent* e = readdir(d))
  {
    const std::string n = e->d_name;
    if (n.rfind(kStagingPrefix, 0) == 0 && IsFolder(this->Out + "/" + n))
    {
      stale.push_back(this->Out + "/" + n);
    }
  }
  closedir(d);
  for (const std::string& s : stale)
  {
    if (DIR* sd = opendir(s.c_str()))
    {
      std::vector<std::string> files;
      while (dirent* e = readdir(sd))
      {
        const std::string n = e->d_name;
        if (n != "." && n != "..")
        {
          files.push_back(s + "/" + n);
        }
      }
      closedir(sd);
      for (const std::string& f : files)
      {
        if (!IsFolder(f))
        {
          unlink(f.c_str());
        }
      }
    }
    rmdir(s.c_str());
  }
}

void OutputTransaction::Stage(const std::string& name, const std::string& bytes)
{
  this->Stage(name, bytes.data(), bytes.size());
}

void OutputTransaction::Stage(const std::string& name, const void* data, std::size_t size)
{
  const auto it = std::find(this->Names.begin(), this->Names.end(), name);
  if (it == this->Names.end())
  {
    throw std::logic_error("output '" + name + "' was not declared");
  }
  const std::string path = this->StagedPath(name);
  const std::string final = this->FinalPath(name);
  auto fail = [&](int fd, int error, const std::string& what) {
    if (fd >= 0)
    {
      close(fd);
    }
    unlink(path.c_str());
    throw InputError("cannot write '" + final + "': " + what + Reason(error));
  };
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    fail(-1, errno, "");
  }
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0)
  {
    const ssize_t w = write(fd, p, std::min<std::size_t>(left, std::size_t(1) << 30));
    if (w < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      fail(fd, errno, std::to_string(size - left) + " of " + std::to_string(size) + " bytes written: ");
    }
    if (w == 0)
    {
      fail(fd, EIO, std::to_string(size - left) + " of " + std::to_string(size) + " bytes written: ");
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  // A file system may report a full disk or an I/O error only when the data is flushed.
  if (fsync(fd) != 0 && errno != EINVAL)
  {
    fail(fd, errno, "flushing: ");
  }
  struct stat st;
  if (fstat(fd, &st) != 0)
  {
    fail(fd, errno, "");
  }
  if (static_cast<std::size_t>(st.st_size) != size)
  {
    fail(fd, EIO, std::to_string(st.st_size) + " of " + std::to_string(size) + " bytes on disk: ");
  }
  if (close(fd) != 0)
  {
    fail(-1, errno, "closing: ");
  }
  this->Staged[static_cast<std::size_t>(it - this->Names.begin())] = true;
}

void OutputTransaction::Commit()
{
  for (std::size_t i = 0; i < this->Names.size(); ++i)
  {
    if (!this->Staged[i])
    {
      throw std::logic_error("output '" + this->Names[i] + "' was not written");
    }
  }
  const std::size_t n = this->Names.size();
  std::vector<bool> existed(n, false), backedUp(n, false);
  std::size_t moved = 0;
  // Undoes the first `moved` renames: a replaced file comes back from its hard link, a new
  // one goes.
  auto rollback = [&]() {
    for (std::size_t j = 0; j < moved; ++j)
    {
      const std::string final = this->FinalPath(this->Names[j]);
      if (backedUp[j])
      {
        std::rename(this->BackupPath(this->Names[j]).c_str(), final.c_str());
      }
      else if (!existed[j])
      {
        unlink(final.c_str());
      }
    }
  };
  gPhase.store(2);
  try
  {
    // Every obstacle is found before the first rename.
    for (const std::string& name : this->Names)
    {
      if (IsFolder(this->FinalPath(name)))
      {
        throw InputError("cannot write '" + this->FinalPath(name) +
          "': a folder of that name is in the way");
      }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::string final = this->FinalPath(this->Names[i]);
      existed[i] = Exists(final);
      // Where hard links are not supported the replaced file cannot be put back after a
      // failed rename; the rename itself still never leaves a partial file.
      backedUp[i] = existed[i] && link(final.c_str(), this->BackupPath(this->Names[i]).c_str()) == 0;
    }
    for (; moved < n; ++moved)
    {
      const std::string& name = this->Names[moved];
      if (std::rename(this->StagedPath(name).c_str(), this->FinalPath(name).c_str()) != 0)
      {
        const int e = errno;
        rollback();
        throw InputError("cannot move '" + this->FinalPath(name) + "' into place: " + Reason(e) +
          "; the output folder is left as it was");
      }
    }
    // The renames reach the disk before the run reports success.
    if (this->LockDescriptor >= 0 && fsync(this->LockDescriptor) != 0 && errno != EINVAL)
    {
      const int e = errno;
      rollback();
      throw InputError("cannot write output folder '" + this->Out + "': flushing: " + Reason(e));
    }
    this->Committed = true;
  }
  catch (...)
  {
    gPhase.store(1);
    if (const int sig = gPendingSignal.load())
    {
      RemoveRegistered();
      ExitOnSignal(sig, false);
    }
    throw;
  }
  const int pending = gPendingSignal.load(); // Cleanup resets it
  this->Cleanup();
  if (pending)
  {
    ExitOnSignal(pending, true);
  }
}

void OutputTransaction::Cleanup()
{
  if (!this->Staging.empty())
  {
    for (const std::string& name : this->Names)
    {
      unlink(this->StagedPath(name).c_str());
      unlink(this->BackupPath(name).c_str());
    }
    rmdir(this->Staging.c_str());
  }
  if (!this->Committed)
  {
    for (auto it = this->CreatedFolders.rbegin(); it != this->CreatedFolders.rend(); ++it)
    {
      rmdir(it->c_str());
    }
  }
  if (this->LockDescriptor >= 0)
  {
    close(this->LockDescriptor); // after the removals: no other run sees them half done
    this->LockDescriptor = -1;
  }
  if (gPhase.load() != 0)
  {
    gPhase.store(0);
    RestoreHandlers();
  }
  gFileCount.store(0);
  gFolderCount.store(0);
  gPendingSignal.store(0);
  this->Staging.clear();
  this->CreatedFolders.clear();
}
}
}
