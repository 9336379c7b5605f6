// File: lossy_transport.hpp
// Loss injection for tests and figures (issue 10, Build item 6). Fast DDS
// 2.9.1's XML cannot name its test transport, so a profile asks for it with a
// participant property (deploy/profiles/lossy-10.xml):
//
//   <property><name>lamas.loss_percent</name><value>10</value></property>
//
// and UseLossyTransportIfAsked swaps each UDPv4 user transport of the profile
// for a test_UDPv4TransportDescriptor with the same interface whitelist and
// buffers that drops that percentage of the DATA, HEARTBEAT and ACKNACK
// messages it sends: every user writer's and reader's, and the heartbeats,
// acknacks and liveliness data of the builtin endpoints. Discovery DATA (SPDP,
// SEDP) itself is never dropped, though a datagram carrying it with a dropped
// heartbeat is lost whole. Each message is dropped at random, independently
// (the transport's drop filters); its own percentage setting, which drops
// exactly every (100 / percentage)-th message of a kind, is not used: periodic
// traffic can lose the same message every period with it (a lockstep run at
// 20% stalled for good). Every process on the profile drops its own share, so
// each hop loses about that much.
//
// The test transport ignores its descriptor's maxInitialPeersRange (Fast DDS
// 2.9.1 builds it on a default UDPv4 configuration, range 4): a port-less
// initial peer would reach participant ids 0..3 only, and two processes
// beyond the fourth on a host would never discover each other (the stalled
// starts of issue 10's loss test). So the port-less UDPv4 initial peers are
// written out, one locator per participant id in the profile's range.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string_view>

namespace lamas::dds {

inline constexpr std::string_view kLossPercentProperty = "lamas.loss_percent";

// Returns the percentage applied (0: no property, nothing changed). Throws
// DdsError on a value outside 0..100 or a profile with no UDPv4 transport.
// `domain` is the participant's: the initial peers' ports derive from it.
int UseLossyTransportIfAsked(int domain, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace lamas::dds
