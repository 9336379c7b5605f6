// File: launch_checks.hpp
// What `lamas launch` proves before it starts any process (issue 11, "check
// before working"), so that a mistake is one line naming the launcher's own
// flag and exit code 2, not a role's refusal after the topology is up:
//   --out DIR           creatable and writable (a file is written and removed)
//   --dds-profile FILE  exists, parses as Fast DDS XML and defines the
//                       participant profile (common/dds/profile.hpp)
//   --security DIR      holds every file the roles of the plan read
// and RoleErrorLine, the last line of a role's log as the launcher forwards it:
// without the terminal colour codes Fast DDS writes.
//
//   CheckLaunchInputs(options);   // throws UsageError
#pragma once

#include <string>
#include <string_view>

#include "services/lamas/launch_command.hpp"

namespace lamas {

// Throws UsageError naming the first flag whose file or directory will not do.
void CheckLaunchInputs(const LaunchOptions& options);

// `text` without ANSI escape sequences (ESC [ ... final byte, and lone ESCs).
std::string StripTerminalCodes(std::string_view text);

// The last non-empty line of the log at `path`, without colour codes ("" when
// there is none).
std::string RoleErrorLine(const std::string& path);

}  // namespace lamas
