// File: participant.hpp
// RAII ownership of the DDS entity tree (style anchor 10): a Participant owns
// its DomainParticipant plus one Publisher and one Subscriber; a Topic<T>
// registers T's generated TopicDataType and owns the topic. Writers and
// readers (writer.hpp, reader.hpp) hold a shared reference to their topic,
// which holds one to its participant, so an entity is deleted only after
// everything created from it, in any destruction order, and a constructor that
// throws part-way leaves nothing behind. The last owner runs
// delete_contained_entities() + delete_participant().
//
//   lamas::dds::Participant participant(domain);        // loopback profile (profile.hpp)
//   lamas::dds::Topic<lamas::wire::Tick> ticks(participant);
//   lamas::dds::Writer<lamas::wire::Tick> writer(ticks);
//   lamas::dds::Reader<lamas::wire::Tick> reader(ticks);
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/dds/profile.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topics.hpp"

namespace lamas::dds {

// Fast DDS computes UDP ports as 7400 + 250 * domain, so 232 is the largest
// domain id whose ports fit in 16 bits.
inline constexpr int kMaxDomainId = 232;

namespace detail {

struct ParticipantCore {
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
  ParticipantCore() = default;
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;
  ~ParticipantCore();
};

struct TopicCore {
  std::shared_ptr<ParticipantCore> owner;
  eprosima::fastdds::dds::Topic* topic = nullptr;
  TopicKind kind = TopicKind::kTick;
  TopicCore() = default;
  TopicCore(const TopicCore&) = delete;
  TopicCore& operator=(const TopicCore&) = delete;
  ~TopicCore();
};

}  // namespace detail

// What a participant says about itself in discovery, and who hears about the others.
struct Seat {
  std::string user_data;
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
};

class Participant {
 public:
  // From the XML participant profile `profile` (throws UsageError when the
  // profile cannot be loaded, DdsError when the participant cannot be created).
  Participant(int domain, const ProfileSelection& profile);
  // The same with DDS Security for one role (nothing more when security.dir
  // is empty); throws DdsError, e.g. when the certificate or permissions are
  // refused by the plugins.
  Participant(int domain, const ProfileSelection& profile, const SecurityFiles& security);
  // The same, announcing `seat.user_data` in discovery (every peer sees it),
  // and, with `seat.listener`, telling it every participant discovered.
  Participant(int domain, const ProfileSelection& profile, const SecurityFiles& security, const Seat& seat);
  // From the default profile: ResolveProfile() (profile.hpp).
  explicit Participant(int domain);
  // From explicit QoS (tools and tests that build QoS in code).
  Participant(int domain, const eprosima::fastdds::dds::DomainParticipantQos& qos);

  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept = default;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain() const { return domain_; }
  // Puts the participant's publisher and subscriber in DDS partition `name`
  // (before any writer or reader is created): endpoints match only those of
  // the same partition ("lamas.*"-style wildcards match several).
  void set_partition(const std::string& name);
  eprosima::fastdds::dds::DomainParticipant& native() const { return *core_->participant; }
  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  int domain_;
  std::shared_ptr<detail::ParticipantCore> core_;
};

namespace detail {
// Registers `type` (once per participant) and creates topic `name` with `kind`;
// throws DdsError, or ContractViolation when the type's keyedness disagrees
// with the QoS table.
std::shared_ptr<TopicCore> MakeTopic(const Participant& participant,
                                     eprosima::fastdds::dds::TypeSupport type,
                                     std::string_view name, TopicKind kind);
}  // namespace detail

// One topic of wire type T. Default name and QoS kind come from TopicTraits<T>;
// the benchmark passes its own names (one type on several topics).
template <class T>
class Topic {
 public:
  explicit Topic(const Participant& participant, std::string_view name = TopicTraits<T>::kName,
                 TopicKind kind = TopicTraits<T>::kKind)
      : core_(detail::MakeTopic(participant,
                                eprosima::fastdds::dds::TypeSupport(
                                    new typename TopicTraits<T>::PubSubType()),
                                name, kind)) {}

  std::string name() const { return core_->topic->get_name(); }
  TopicKind kind() const { return core_->kind; }
  const std::shared_ptr<detail::TopicCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::TopicCore> core_;
};

}  // namespace lamas::dds
