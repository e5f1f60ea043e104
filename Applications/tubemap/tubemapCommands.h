// SPDX-License-Identifier: BSD-3-Clause
// The tubemap tool's commands: each declares its options and runs.
#ifndef tubemapCommands_h
#define tubemapCommands_h

#include "tubemapCommandLine.h"

#include <string>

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
}
}

#endif
