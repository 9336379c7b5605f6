#include "common/dds/participant.hpp"

#include <cstdlib>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include "common/dds/dds_error.hpp"
#include "common/dds/fresh_identity.hpp"
#include "common/dds/lossy_transport.hpp"

namespace lamas::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

void CheckDomain(int domain) {
  if (domain < 0 || domain > kMaxDomainId) {
    throw UsageError("DDS domain id " + std::to_string(domain) + " is outside 0.." +
                   std::to_string(kMaxDomainId));
  }
}

// Fast DDS reports transport trouble (an SHM port it declared unhealthy, a
// locator it could not open) only as warnings, which it hides by default;
// LAMAS_DDS_LOG=warning|info shows them in the process's log.
void ApplyLogLevelFromEnvironment() {
  const char* level = std::getenv("LAMAS_DDS_LOG");
  if (level == nullptr || *level == '\0') return;
  const std::string value(level);
  if (value == "error") {
    fdds::Log::SetVerbosity(fdds::Log::Kind::Error);
  } else if (value == "warning") {
    fdds::Log::SetVerbosity(fdds::Log::Kind::Warning);
  } else if (value == "info") {
    fdds::Log::SetVerbosity(fdds::Log::Kind::Info);
  } else {
    throw UsageError("LAMAS_DDS_LOG='" + value + "': expected error, warning or info");
  }
}

// Completes `core` (whose participant is set) with its publisher and
// subscriber; a throw here still deletes the participant via ~ParticipantCore.
std::shared_ptr<detail::ParticipantCore> Complete(std::shared_ptr<detail::ParticipantCore> core) {
  core->publisher = RequireEntity(core->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT),
                                  "DDS publisher");
  core->subscriber = RequireEntity(
      core->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT), "DDS subscriber");
  return core;
}

}  // namespace

namespace detail {

ParticipantCore::~ParticipantCore() {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

TopicCore::~TopicCore() {
  if (topic != nullptr) owner->participant->delete_topic(topic);
}

std::shared_ptr<TopicCore> MakeTopic(const Participant& participant, fdds::TypeSupport type,
                                     std::string_view name, TopicKind kind) {
  const bool keyed = type->m_isGetKeyDefined;
  LAMAS_CHECK(keyed == PolicyFor(kind).keyed,
              std::string("type ") + type.get_type_name() + " and its QoS kind agree on @key");
  fdds::DomainParticipant& dp = participant.native();
  if (dp.find_type(type.get_type_name()).empty()) {
    CheckReturn(type.register_type(&dp), "register DDS type " + type.get_type_name());
  }
  auto core = std::make_shared<TopicCore>();
  core->owner = participant.core();
  core->kind = kind;
  const std::string topic_name(name);
  core->topic = RequireEntity(
      dp.create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT),
      "DDS topic '" + topic_name + "' (one Topic object per name and participant)");
  return core;
}

}  // namespace detail

Participant::Participant(int domain, const ProfileSelection& profile)
    : Participant(domain, profile, SecurityFiles{}) {}

Participant::Participant(int domain, const ProfileSelection& profile, const SecurityFiles& security)
    : Participant(domain, profile, security, Seat{}) {}

Participant::Participant(int domain, const ProfileSelection& profile, const SecurityFiles& security, const Seat& seat)
    : domain_(domain) {
  CheckDomain(domain);
  ApplyLogLevelFromEnvironment();
  LoadProfile(profile);
  fdds::DomainParticipantQos qos;
  CheckReturn(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(profile.name, qos),
              "DDS participant profile '" + profile.name + "'");
  AddSecurityProperties(security, qos);
  UseFreshShmPort(qos);
  UseLossyTransportIfAsked(domain, qos);
  if (!seat.user_data.empty()) qos.user_data().data_vec({seat.user_data.begin(), seat.user_data.end()});
  auto core = std::make_shared<detail::ParticipantCore>();
  core->participant = RequireEntity(
      CreateFreshParticipant(domain, qos, seat.listener),
      security.dir.empty()
          ? "DDS participant from profile '" + profile.name + "' in " + profile.file
          : "secure DDS participant (role '" + security.role + "', " + security.dir +
                "): its certificate, permissions or governance were refused");
  core_ = Complete(std::move(core));
}

Participant::Participant(int domain) : Participant(domain, ResolveProfile()) {}

void Participant::set_partition(const std::string& name) {
  fdds::PublisherQos pub;
  core_->publisher->get_qos(pub);
  pub.partition().clear();
  pub.partition().push_back(name.c_str());
  CheckReturn(core_->publisher->set_qos(pub), "DDS partition '" + name + "' on the publisher");
  fdds::SubscriberQos sub;
  core_->subscriber->get_qos(sub);
  sub.partition().clear();
  sub.partition().push_back(name.c_str());
  CheckReturn(core_->subscriber->set_qos(sub), "DDS partition '" + name + "' on the subscriber");
}

Participant::Participant(int domain, const fdds::DomainParticipantQos& qos) : domain_(domain) {
  CheckDomain(domain);
  auto core = std::make_shared<detail::ParticipantCore>();
  core->participant = RequireEntity(
      fdds::DomainParticipantFactory::get_instance()->create_participant(
          static_cast<fdds::DomainId_t>(domain), qos),
      "DDS participant on domain " + std::to_string(domain));
  core_ = Complete(std::move(core));
}

}  // namespace lamas::dds
