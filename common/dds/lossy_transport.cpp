#include "common/dds/lossy_transport.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include "common/dds/dds_error.hpp"

namespace lamas::dds {
namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::LocatorList_t;

int LossPercent(const std::string& value) {
  int percent = -1;
  try {
    std::size_t used = 0;
    percent = std::stoi(value, &used);
    if (used != value.size()) percent = -1;
  } catch (const std::exception&) {
    percent = -1;
  }
  if (percent < 0 || percent > 100) {
    throw DdsError("DDS profile property " + std::string(kLossPercentProperty) + " = '" + value +
                   "': expected a percentage 0..100");
  }
  return percent;
}

// Each port-less UDPv4 initial peer becomes one locator per participant id
// 0..range-1 (their well-known metatraffic ports), which is what Fast DDS
// makes of it when the transport honours the profile's maxInitialPeersRange.
void ExpandInitialPeers(int domain, std::uint32_t range, eprosima::fastdds::dds::WireProtocolConfigQos& wire) {
  LocatorList_t expanded;
  for (const Locator_t& peer : wire.builtin.initialPeersList) {
    if (peer.kind != LOCATOR_KIND_UDPv4 || peer.port != 0) {
      expanded.push_back(peer);
      continue;
    }
    for (std::uint32_t id = 0; id < range; ++id) {
      Locator_t one = peer;
      one.port = wire.port.getUnicastPort(static_cast<std::uint32_t>(domain), id);
      expanded.push_back(one);
    }
  }
  wire.builtin.initialPeersList = expanded;
}

}  // namespace

int UseLossyTransportIfAsked(int domain, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const std::string* value = eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(
      qos.properties(), std::string(kLossPercentProperty));
  if (value == nullptr) return 0;
  const int percent = LossPercent(*value);
  bool swapped = false;
  std::uint32_t peer_range = 0;
  for (auto& transport : qos.transport().user_transports) {
    const auto udp = std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(transport);
    if (!udp) continue;
    auto lossy = std::make_shared<rtps::test_UDPv4TransportDescriptor>();
    lossy->interfaceWhiteList = udp->interfaceWhiteList;
    lossy->maxInitialPeersRange = udp->maxInitialPeersRange;
    lossy->maxMessageSize = udp->maxMessageSize;
    lossy->sendBufferSize = udp->sendBufferSize;
    lossy->receiveBufferSize = udp->receiveBufferSize;
    lossy->TTL = udp->TTL;
    const auto drop = static_cast<std::uint8_t>(percent);
    lossy->dropDataMessagesPercentage = drop;
    lossy->dropHeartbeatMessagesPercentage = drop;
    lossy->dropAckNackMessagesPercentage = drop;
    transport = lossy;
    peer_range = std::max(peer_range, udp->maxInitialPeersRange);
    swapped = true;
  }
  if (!swapped) {
    throw DdsError("DDS profile property " + std::string(kLossPercentProperty) +
                   " needs a UDPv4 user transport in the profile");
  }
  ExpandInitialPeers(domain, peer_range, qos.wire_protocol());
  return percent;
}

}  // namespace lamas::dds
