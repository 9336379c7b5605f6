#include "common/dds/socket_buffers.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fstream>
#include <memory>

#include "common/core/number_text.hpp"

namespace lamas::dds {
namespace {

std::optional<std::uint64_t> ReadNumber(const std::string& path) {
  std::ifstream in(path);
  std::uint64_t value = 0;
  if (!(in >> value)) return std::nullopt;
  return value;
}

std::string Megabytes(std::uint64_t bytes) {
  return RoundedText(static_cast<double>(bytes) / 1e6, 3) + " MB";
}

}  // namespace

std::optional<KernelSocketLimits> ReadKernelSocketLimits(const std::string& dir) {
  const std::optional<std::uint64_t> rmem_default = ReadNumber(dir + "/rmem_default");
  const std::optional<std::uint64_t> rmem_max = ReadNumber(dir + "/rmem_max");
  if (!rmem_default || !rmem_max) return std::nullopt;
  return KernelSocketLimits{*rmem_default, *rmem_max};
}

std::uint64_t GrantedReceiveBuffer(std::uint64_t requested, const KernelSocketLimits& limits) {
  if (requested == 0) return limits.rmem_default;
  return 2 * std::min(requested, limits.rmem_max);
}

std::optional<std::uint64_t> ProfileUdpReceiveBuffer(const ProfileSelection& selection) {
  namespace fdds = eprosima::fastdds::dds;
  LoadProfile(selection);
  fdds::DomainParticipantQos qos;
  fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(selection.name,
                                                                                   qos);
  if (qos.transport().use_builtin_transports) return 0;
  std::optional<std::uint64_t> smallest;
  for (const auto& transport : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(
            transport)) {
      return std::nullopt;
    }
    const auto udp =
        std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport);
    if (!udp) continue;
    smallest =
        std::min<std::uint64_t>(smallest.value_or(udp->receiveBufferSize), udp->receiveBufferSize);
  }
  return smallest.value_or(0);
}

std::optional<std::string> BurstWarning(std::uint64_t burst_bytes, std::uint64_t requested,
                                        const KernelSocketLimits& limits) {
  const std::uint64_t granted = GrantedReceiveBuffer(requested, limits);
  if (burst_bytes <= granted) return std::nullopt;
  std::string line = "a store publication can carry the whole table, " + Megabytes(burst_bytes) +
                     ", to each reader at once, but each UDP socket here holds " +
                     Megabytes(granted);
  // The request and the cap each allow half the buffer they grant.
  const std::uint64_t needed = (burst_bytes + 1) / 2;
  const bool profile_short = requested < needed;
  const bool kernel_short = limits.rmem_max < needed;
  if (profile_short) {
    line += requested == 0
                ? " (the DDS profile sets no receiveBufferSize: net.core.rmem_default)"
                : " (the DDS profile's receiveBufferSize is " + std::to_string(requested) + ")";
  } else {
    line += " (net.core.rmem_max is " + std::to_string(limits.rmem_max) + ")";
  }
  line += ": readers will drop datagrams and wait for repairs (half the speed on the 16x16 grid). ";
  std::string fix;
  if (kernel_short) {
    const std::uint64_t cap = std::max<std::uint64_t>(needed, std::uint64_t{16} << 20);
    fix = "sysctl -w net.core.rmem_max=" + std::to_string(cap) +
          " net.core.wmem_max=" + std::to_string(cap);
  }
  if (profile_short) {
    if (!fix.empty()) fix += ", and ";
    fix += "set receiveBufferSize to at least " + std::to_string(needed) +
           " in the profile's UDPv4 transport (as deploy/profiles/loopback.xml does)";
  }
  return line + "Raise it: " + fix;
}

}  // namespace lamas::dds
