// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapBatchCohort.h"

#include "tubemapCommandLine.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;
using Json = BatchJson;

const char* SignalName(int s)
{
  return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : s == SIGHUP ? "SIGHUP" : "a signal";
}

bool IsComplete(const Json& record)
{
  return record.is_object() && (record.value("status", "") == "ok" || record.value("status", "") == "defective");
}

// DIR/ID/study.json: null when DIR/ID does not exist. A DIR/ID without a readable record is not
// ours: refused (exit 3) rather than overwritten.
Json ReadRecord(const BatchOptions& o, const std::string& id)
{
  const std::string folder = BatchStudyFolder(o, id);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec)))
  {
    return nullptr;
  }
  Json r;
  try
  {
    std::ifstream in(folder + "/" + kBatchRecordName);
    if (in)
    {
      r = Json::parse(in);
    }
  }
  catch (const std::exception&)
  {
    r = nullptr;
  }
  if (!r.is_object() || r.value("id", "") != id || !r.contains("status"))
  {
    throw InputError("'" + folder + "' exists but is not a study folder of tubemap batch (no "
                     "readable " + kBatchRecordName + "): move it away or choose another --out");
  }
  return r;
}

std::string Quote(const std::string& s)
{
  if (s.find_first_of(",\"\n\r") == std::string::npos)
  {
    return s;
  }
  std::string q = "\"";
  for (char c : s)
  {
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return q + "\"";
}
}

BatchCohort::BatchCohort(const BatchOptions& o, std::vector<BatchStudy> studies)
  : Options(o)
  , Studies(std::move(studies))
  , Records(this->Studies.size(), Json(nullptr))
{
}

BatchCohort::~BatchCohort()
{
  if (this->LockDescriptor >= 0)
  {
    close(this->LockDescriptor);
  }
}

void BatchCohort::Open()
{
  CheckOutputFolder(this->Options.Out);
  for (const BatchStudy& study : this->Studies)
  {
    ReadRecord(this->Options, study.Id); // a folder in the way is refused before DIR is touched
  }
  MakeDirectories(this->Options.Out);
  const std::string lock = this->Options.Out + "/" + kBatchLockName;
  this->LockDescriptor = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (this->LockDescriptor < 0)
  {
    throw InputError("cannot create '" + lock + "': " + std::strerror(errno));
  }
  if (flock(this->LockDescriptor, LOCK_EX | LOCK_NB) != 0)
  {
    throw InputError("output folder '" + this->Options.Out + "' is in use by another tubemap batch");
  }
  for (std::size_t i = 0; i < this->Studies.size(); ++i)
  {
    const std::string& id = this->Studies[i].Id;
    std::error_code ec;
    fs::remove_all(BatchPartialFolder(this->Options, id), ec);
    fs::remove_all(BatchPartialFolder(this->Options, id) + ".replaced", ec);
    const Json r = ReadRecord(this->Options, id);
    if (IsComplete(r))
    {
      this->Records[i] = r;
      ++this->Skipped;
    }
    else if (r.is_object() && !this->Options.RetryFailed)
    {
      this->Records[i] = r;
      ++this->FailedEarlier;
    }
    else
    {
      this->FailedEarlier += r.is_object();
      this->Queue.push_back(i);
    }
  }
  if (!this->Options.Quiet && (this->Skipped || this->FailedEarlier))
  {
    std::string failed;
    if (this->FailedEarlier)
    {
      failed = "; " + std::to_string(this->FailedEarlier) + " failed earlier (" +
        (this->Options.RetryFailed ? "run again" : "kept: --retry-failed runs them again") + ")";
    }
    std::fprintf(stderr, "tubemap: batch: %zu of %zu studies complete from an earlier run (skipped)%s\n",
      this->Skipped, this->Studies.size(), failed.c_str());
  }
  this->WriteSummary();
}

std::size_t BatchCohort::Next()
{
  const std::size_t i = this->Queue.front();
  this->Queue.pop_front();
  ++this->Outstanding;
  return i;
}

void BatchCohort::Record(Json r)
{
  const std::size_t i = r.value("index", static_cast<std::size_t>(0));
  r.erase("index");
  if (i >= this->Records.size())
  {
    return;
  }
  this->Records[i] = r;
  ++this->Done;
  this->Outstanding -= this->Outstanding > 0;
  if (!this->Options.Quiet)
  {
    const std::string status = r.value("status", "");
    const std::string error = r["error"].is_string() ? r["error"].get<std::string>() : "";
    std::fprintf(stderr, "tubemap: batch: study %s %s in %.1f s on rank %d (%zu of %zu run)%s%s\n",
      this->Studies[i].Id.c_str(), status.c_str(), r.value("seconds", 0.0), r.value("rank", 0),
      this->Done, this->Done + this->Queue.size() + this->Outstanding, error.empty() ? "" : ": ",
      error.c_str());
  }
  this->WriteSummary();
}

void BatchCohort::WriteSummary() const
{
  std::ostringstream csv;
  csv << "id,status,exit_code,seconds,flipped_triangles,defects,rank,error\n";
  Json rows = Json::array();
  std::size_t counts[4] = { 0, 0, 0, 0 }; // ok, defective, failed, pending
  for (std::size_t i = 0; i < this->Studies.size(); ++i)
  {
    const Json& r = this->Records[i];
    const std::string status = r.is_object() ? r.value("status", "failed") : "pending";
    counts[status == "ok" ? 0 : status == "defective" ? 1 : status == "failed" ? 2 : 3]++;
    auto field = [&](const char* key) {
      if (!r.is_object() || !r.contains(key) || r[key].is_null())
      {
        return std::string();
      }
      return r[key].is_string() ? r[key].get<std::string>() : r[key].dump();
    };
    csv << this->Studies[i].Id << ',' << status << ',' << field("exit_code") << ','
        << field("seconds") << ',' << field("flipped_triangles") << ',' << field("defects")
        << ',' << field("rank") << ',' << Quote(field("error")) << '\n';
    Json row;
    row["id"] = this->Studies[i].Id;
    row["status"] = status;
    for (const char* key : { "exit_code", "seconds", "flipped_triangles", "defects",
           "defect_kinds", "valid", "error", "rank", "host", "started_utc" })
    {
      row[key] = r.is_object() && r.contains(key) ? r[key] : Json(nullptr);
    }
    row["folder"] = r.is_object() ? Json(this->Studies[i].Id) : Json(nullptr);
    rows.push_back(row);
  }
  Json j;
  j["manifest"] = this->Options.Manifest;
  j["studies"] = this->Studies.size();
  j["ok"] = counts[0];
  j["defective"] = counts[1];
  j["failed"] = counts[2];
  j["pending"] = counts[3];
  j["complete"] = counts[3] == 0;
  j["results"] = rows;
  WriteFileAtomically(this->Options.Out + "/summary.csv", csv.str());
  WriteFileAtomically(this->Options.Out + "/summary.json", j.dump(2) + "\n");
}

int BatchCohort::Finish() const
{
  std::vector<std::size_t> failed, defective;
  for (std::size_t i = 0; i < this->Studies.size(); ++i)
  {
    const std::string s = this->Records[i].is_object() ? this->Records[i].value("status", "") : "";
    if (s == "failed")
    {
      failed.push_back(i);
    }
    else if (s == "defective")
    {
      defective.push_back(i);
    }
  }
  const std::string where = this->Options.Out + "/summary.csv";
  if (!failed.empty())
  {
    const Json& first = this->Records[failed[0]];
    const std::string reason = first["error"].is_string() ? first["error"].get<std::string>() : "";
    std::fprintf(stderr,
      "tubemap: error: %zu of %zu studies failed (%s: %s%s); see %s (--retry-failed runs them "
      "again)\n",
      failed.size(), this->Studies.size(), this->Studies[failed[0]].Id.c_str(), reason.c_str(),
      failed.size() > 1 ? (", and " + std::to_string(failed.size() - 1) + " more").c_str() : "",
      where.c_str());
    return ExitFailure;
  }
  if (!defective.empty())
  {
    std::string ids;
    for (std::size_t k = 0; k < defective.size() && k < 5; ++k)
    {
      ids += (k ? ", " : "") + this->Studies[defective[k]].Id;
    }
    std::fprintf(stderr, "tubemap: error: %zu of %zu maps are defective (%s%s); see %s\n",
      defective.size(), this->Studies.size(), ids.c_str(), defective.size() > 5 ? ", ..." : "",
      where.c_str());
    return ExitDefectiveMap;
  }
  if (!this->Options.Quiet)
  {
    std::fprintf(stderr, "tubemap: batch: %zu studies complete in %s\n", this->Studies.size(),
      this->Options.Out.c_str());
  }
  return ExitOk;
}

int BatchCohort::Interrupted(int sig) const
{
  std::size_t complete = 0;
  for (const Json& r : this->Records)
  {
    complete += IsComplete(r);
  }
  std::fprintf(stderr,
    "tubemap: error: interrupted by %s; %zu of %zu studies complete, the running ones stopped "
    "(run the same command again to go on)\n",
    SignalName(sig), complete, this->Studies.size());
  return 128 + sig;
}
}
}
