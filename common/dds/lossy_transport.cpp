#include "common/dds/lossy_transport.hpp"

#include <memory>
#include <string>

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include "common/dds/dds_error.hpp"

namespace lamas::dds {

namespace rtps = eprosima::fastdds::rtps;

int UseLossyTransportIfAsked(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const std::string* value = eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(
      qos.properties(), std::string(kLossPercentProperty));
  if (value == nullptr) return 0;
  int percent = -1;
  try {
    std::size_t used = 0;
    percent = std::stoi(*value, &used);
    if (used != value->size()) percent = -1;
  } catch (const std::exception&) {
    percent = -1;
  }
  if (percent < 0 || percent > 100) {
    throw DdsError("DDS profile property " + std::string(kLossPercentProperty) + " = '" + *value +
                   "': expected a percentage 0..100");
  }
  bool swapped = false;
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
    swapped = true;
  }
  if (!swapped) {
    throw DdsError("DDS profile property " + std::string(kLossPercentProperty) +
                   " needs a UDPv4 user transport in the profile");
  }
  return percent;
}

}  // namespace lamas::dds
