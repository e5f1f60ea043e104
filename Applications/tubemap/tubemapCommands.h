// SPDX-License-Identifier: BSD-3-Clause
// The tubemap tool's commands: each declares its options and runs.
#ifndef tubemapCommands_h
#define tubemapCommands_h

#include "tubemapCommandLine.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

namespace tubemap
{
namespace cli
{
// The help text of a command, or empty for an unknown command.
std::string CommandHelp(const std::string& command);

Arguments PhantomArguments();
int RunPhantom(const Arguments& args);

std::string MapCommandHelp();
Arguments MapArguments();
int RunMap(const Arguments& args);
// The command-line checks of `tubemap map` (UsageError), without its checks of the input files:
// tubemap batch refuses a manifest row that `tubemap map` would refuse as a command line.
void CheckMapCommandLine(const Arguments& args);

std::string RegisterCommandHelp();
Arguments RegisterArguments();
int RunRegister(const Arguments& args);
// `tubemap flythrough` and `tubemap coverage` (tubemapReadingCommands.cxx, issue 23).
std::string FlyThroughCommandHelp();
Arguments FlyThroughArguments();
int RunFlyThrough(const Arguments& args);
std::string CoverageCommandHelp();
Arguments CoverageArguments();
int RunCoverage(const Arguments& args);

class OutputTransaction;
// `data` as appended raw LZ4 .vtp, `image` as PNG, staged into `output` (tubemapMapCommand.cxx).
void StagePolyData(OutputTransaction& output, const std::string& name, vtkPolyData* data);
void StagePNG(OutputTransaction& output, const std::string& name, vtkImageData* image);

std::string BatchCommandHelp();
// `tubemap batch MANIFEST --out DIR ...`: `args` are the words after "batch".
int RunBatch(const std::vector<std::string>& args);
}
}

#endif
