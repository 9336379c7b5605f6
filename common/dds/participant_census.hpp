// File: participant_census.hpp
// How many other participants a participant has discovered on its domain, from
// Fast DDS's discovery callback (a listener that only counts: no entity is
// created or deleted in it, design anchor 11). `lamas monitor` uses it to tell
// an empty domain from one whose run it cannot read (a secure run).
//
//   ParticipantCensus census(node.participant);   // before it is destroyed
//   if (census.count() > 0 && no GameSpec) ...
#pragma once

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <mutex>
#include <set>

#include "common/dds/participant.hpp"

namespace lamas::dds {

class ParticipantCensus {
 public:
  explicit ParticipantCensus(const Participant& participant);
  ~ParticipantCensus();
  ParticipantCensus(const ParticipantCensus&) = delete;
  ParticipantCensus& operator=(const ParticipantCensus&) = delete;

  int count() const;

 private:
  class Listener : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    explicit Listener(ParticipantCensus& census) : census_(census) {}
    void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                  eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

   private:
    ParticipantCensus& census_;
  };

  const Participant& participant_;
  Listener listener_{*this};
  mutable std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> seen_;
};

}  // namespace lamas::dds
