// File: launch_checks.hpp
// What `lamas launch` proves before it starts any process (issue 11, "check
// before working"), so that a mistake is one line naming the launcher's own
// flag and exit code 2, not a role's refusal after the topology is up:
//   --out DIR           creatable and writable (a file is written and removed)
//   --dds-profile FILE  exists, parses as Fast DDS XML and defines the
//                       participant profile (common/dds/profile.hpp)
//   --security DIR      holds every file the roles of the plan read
// and warns when the host's UDP socket buffers cannot hold a publication of
// the whole table (SocketBufferWarning),
// and RoleErrorLine, the last line of a role's log as the launcher forwards it:
// without the terminal colour codes Fast DDS writes.
//
//   CheckLaunchInputs(options);   // throws UsageError
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/core/markov_game.hpp"
#include "services/lamas/launch_command.hpp"

namespace lamas {

// Throws UsageError naming the first flag whose file or directory will not do.
void CheckLaunchInputs(const LaunchOptions& options);

// A warning when a publication of `game`'s whole table to one reader does
// not fit the UDP receive buffer this host grants the profile's sockets
// (common/dds/socket_buffers.hpp); nullopt when it fits, when the profile
// carries local data over shared memory, or when /proc/sys cannot be read.
std::optional<std::string> SocketBufferWarning(const MarkovGame& game, const std::string& profile);

// `text` without ANSI escape sequences (ESC [ ... final byte, and lone ESCs).
std::string StripTerminalCodes(std::string_view text);

// The last non-empty line of the log at `path`, without colour codes ("" when
// there is none).
std::string RoleErrorLine(const std::string& path);

}  // namespace lamas
