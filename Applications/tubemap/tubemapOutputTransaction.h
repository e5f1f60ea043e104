// SPDX-License-Identifier: BSD-3-Clause
// All-or-nothing output of a command: every file of the run is written into a staging folder
// inside the output folder and moved into place only when all of them are complete.
#ifndef tubemapOutputTransaction_h
#define tubemapOutputTransaction_h

#include <cstddef>
#include <string>
#include <vector>

namespace tubemap
{
namespace cli
{
// One run's output set. Construct it before the computation: it checks the output folder
// (every existing component a folder, a symbolic link only to an existing folder, writable),
// refuses a name of the set that is a folder there, creates the output folder when missing,
// locks it (flock on the folder itself, so a second run into it is refused at once and nothing
// is left on disk), removes the staging folders of killed runs, creates its own staging
// folder, and installs SIGINT/SIGTERM/SIGHUP handlers that remove the staging folder and the
// folders it created, then exit 128 + signal with one "tubemap: error:" line. SIGXFSZ is
// ignored so that a file size limit is a write error (EFBIG), not a kill.
//
// Stage() writes a finished file into the staging folder; Commit() moves every file into
// place (refusing first, with nothing changed, when a name of the set has become a folder;
// putting back what it replaced when a rename fails). Not committed, the destructor leaves the
// output folder as it was: the staging folder and any folder it created are removed.
//
// Errors are InputError (exit 3: an output cannot be written) naming the final path and the
// system's reason. One instance per process (the signal handlers are process-wide).
class OutputTransaction
{
public:
  OutputTransaction(const std::string& folder, const std::vector<std::string>& names);
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Writes `size` bytes as the staged file `name` (one of the names given at construction):
  // every write checked, short writes continued, the size checked, fsync'd and closed checked.
  void Stage(const std::string& name, const void* data, std::size_t size);
  void Stage(const std::string& name, const std::string& bytes);
  // Moves every staged file into place. Throws, with the output folder as it was, unless every
  // name was staged and every rename succeeded.
  void Commit();

  const std::string& Folder() const { return this->Out; }
  // Where `name` ends up: Folder()/name.
  std::string FinalPath(const std::string& name) const;

private:
  void Open(const std::string& folder, const std::vector<std::string>& names);
  void Lock();
  void RemoveStaleStaging();
  void Cleanup();
  std::string StagedPath(const std::string& name) const;
  std::string BackupPath(const std::string& name) const;

  std::string Out;
  std::string Staging;
  std::vector<std::string> Names;
  std::vector<bool> Staged;
  std::vector<std::string> CreatedFolders; // by this run, outermost first
  int LockDescriptor = -1;
  bool Committed = false;
};
}
}

#endif
