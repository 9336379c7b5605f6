// File: fresh_identity.hpp
// Why a restarted lamas process must not look like the process it replaces on
// the wire (Fast DDS 2.9.1; issue 5, recovery):
//  * Shared-memory port. A new participant takes the lowest shared-memory port
//    that is free or whose owner died, and removes a dead owner's segment to
//    create its own. Live peers keep writing into their mapping of the removed
//    segment (fixed upstream after 2.9: eProsima/Fast-DDS#4728), so the new
//    process gets nothing from them over SHM: a store restarted by the
//    supervisor sometimes waited forever for the durable game spec.
//    UseFreshShmPort gives the participant a port drawn at random above the
//    16-bit range, where no well-known port lies and no dead process was.
//  * GUID prefix. Fast DDS builds it from vendor, host, pid and participant id.
//    A container restarts with the same pid and id (eProsima/Fast-DDS#1534);
//    back within the old lease, peers take it for the old participant and do
//    not resend durable data. CreateFreshParticipant keeps the vendor, host and
//    process bytes (SHM and intraprocess decisions read them) and draws the
//    last four at random.
#pragma once

#include <cstdint>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace lamas::dds {

// The first port UseFreshShmPort may draw; every well-known port is below.
inline constexpr std::uint32_t kFirstFreshShmPort = 1u << 16;

// Adds an explicit default unicast locator list (SHM on a fresh port, UDPv4 on
// the participant's well-known port) when the QoS has SHM, otherwise only UDPv4,
// and no explicit user locators; leaves any other QoS as it is. True when it did.
bool UseFreshShmPort(eprosima::fastdds::dds::DomainParticipantQos& qos);

// create_participant with a GUID prefix no earlier process had; nullptr when
// Fast DDS refuses the QoS (e.g. security plugins refusing the files).
// `listener` (may be null) hears every discovery from the start.
eprosima::fastdds::dds::DomainParticipant* CreateFreshParticipant(
    int domain, eprosima::fastdds::dds::DomainParticipantQos qos,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

}  // namespace lamas::dds
