// File: lossy_transport.hpp
// Loss injection for tests and figures (issue 10, Build item 6). Fast DDS
// 2.9.1's XML cannot name its test transport, so a profile asks for it with a
// participant property (deploy/profiles/lossy-10.xml):
//
//   <property><name>lamas.loss_percent</name><value>10</value></property>
//
// and UseLossyTransportIfAsked swaps each UDPv4 user transport of the profile
// for a test_UDPv4TransportDescriptor with the same interface whitelist, peer
// range and buffers that drops that percentage of the user DATA, HEARTBEAT and
// ACKNACK messages it sends (discovery DATA is never dropped). Every process
// on the profile drops its own share, so each hop loses about that much.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string_view>

namespace lamas::dds {

inline constexpr std::string_view kLossPercentProperty = "lamas.loss_percent";

// Returns the percentage applied (0: no property, nothing changed). Throws
// DdsError on a value outside 0..100 or a profile with no UDPv4 transport.
int UseLossyTransportIfAsked(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace lamas::dds
