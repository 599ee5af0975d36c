// Subcommands of build/bin/athletics. Each takes the arguments after its own name
// (args[0] is the first argument, not the subcommand), returns an ExitCode, and may throw
// InputError / RunError, which main() reports.
#pragma once

#include <string>
#include <vector>

namespace athletics::cli {

int runCheck(const std::vector<std::string>& args);    // check_command.cpp
int runSim(const std::vector<std::string>& args);      // sim_command.cpp
int runInspect(const std::vector<std::string>& args);  // inspect_command.cpp
int runRender(const std::vector<std::string>& args);   // render_command.cpp
int runPreview(const std::vector<std::string>& args);  // render_command.cpp

// The project root holding assets/: $ATHLETICS_ROOT, else the source tree built from.
std::string defaultProjectRoot();

}  // namespace athletics::cli
