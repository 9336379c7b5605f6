// File: socket_buffers.hpp
// How much a participant's UDP sockets can hold, and the warning `lamas
// launch` gives when a store's publication will not fit. A store publishes up
// to its whole table to every reader at once (every shard changed in a
// lockstep step with all dummies acting, or between two async publications):
// 4.2 MB on the 16x16 grid. What a reader's socket cannot hold the kernel
// drops, and each drop waits for a NACK and a repair; with the 208 KiB
// default that was 39% of the run's datagrams and half the lockstep speed
// (docs/dds-figures.md, "Socket buffers"). The shipped profiles ask for
// 16 MiB; the kernel grants at most net.core.rmem_max of it.
//
//   auto limits = dds::ReadKernelSocketLimits();
//   auto asked = dds::ProfileUdpReceiveBuffer(dds::ResolveProfile(flag));
//   if (limits && asked) warning = dds::BurstWarning(table_bytes, *asked, *limits);
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/dds/profile.hpp"

namespace lamas::dds {

struct KernelSocketLimits {
  std::uint64_t rmem_default = 0;  // a socket's receive buffer when nobody sets one
  std::uint64_t rmem_max = 0;      // the most SO_RCVBUF may ask for
};

// net.core.rmem_default and rmem_max from `dir`; nullopt when either cannot
// be read (no /proc/sys in a locked-down container).
std::optional<KernelSocketLimits> ReadKernelSocketLimits(
    const std::string& dir = "/proc/sys/net/core");

// The receive buffer Linux gives a socket that asked for `requested` bytes
// (0: asked for nothing, as Fast DDS does without receiveBufferSize):
// SO_RCVBUF is capped at rmem_max and doubled for the kernel's bookkeeping.
std::uint64_t GrantedReceiveBuffer(std::uint64_t requested, const KernelSocketLimits& limits);

// The smallest receiveBufferSize over the UDPv4 transports of the participant
// profile `selection` names (loaded by LoadProfile, which may throw), 0 when one of them sets none
// or the profile uses Fast DDS's builtin transports; nullopt when the profile has a shared-memory
// transport (local user data goes there, not over UDP).
std::optional<std::uint64_t> ProfileUdpReceiveBuffer(const ProfileSelection& selection);

// One line for the user when a publication of `burst_bytes` to one reader
// does not fit the receive buffer granted for `requested` bytes, naming what
// to change (the kernel's cap or the profile); nullopt when it fits.
std::optional<std::string> BurstWarning(std::uint64_t burst_bytes, std::uint64_t requested,
                                        const KernelSocketLimits& limits);

}  // namespace lamas::dds
