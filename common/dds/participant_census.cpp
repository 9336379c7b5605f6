#include "common/dds/participant_census.hpp"

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>

namespace lamas::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

ParticipantCensus::ParticipantCensus(const Participant& participant) : participant_(participant) {
  participant_.native().set_listener(&listener_, fdds::StatusMask::none());
}

ParticipantCensus::~ParticipantCensus() { participant_.native().set_listener(nullptr, fdds::StatusMask::none()); }

int ParticipantCensus::count() const {
  const std::lock_guard lock(mutex_);
  return static_cast<int>(seen_.size());
}

void ParticipantCensus::Listener::on_participant_discovery(fdds::DomainParticipant* /*participant*/,
                                                           ParticipantDiscoveryInfo&& info) {
  const std::lock_guard lock(census_.mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      census_.seen_.insert(info.info.m_guid.guidPrefix);
      break;
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      census_.seen_.erase(info.info.m_guid.guidPrefix);
      break;
    default:
      break;
  }
}

}  // namespace lamas::dds
