#include "common/dds/fresh_identity.hpp"

#include <memory>
#include <random>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/TransportInterface.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace lamas::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::LocatorList_t;

std::uint32_t RandomBits() {
  static std::random_device device;
  return device();
}

// The SHM descriptor among the transports, or nullptr; `others_udpv4` tells
// whether every other transport is UDPv4 (the only case rewritten here).
std::shared_ptr<frtps::SharedMemTransportDescriptor> ShmTransport(const fdds::DomainParticipantQos& qos,
                                                                  bool& others_udpv4) {
  others_udpv4 = true;
  std::shared_ptr<frtps::SharedMemTransportDescriptor> shm;
  for (const auto& descriptor : qos.transport().user_transports) {
    if (auto s = std::dynamic_pointer_cast<frtps::SharedMemTransportDescriptor>(descriptor)) {
      shm = s;
    } else if (!std::dynamic_pointer_cast<frtps::UDPv4TransportDescriptor>(descriptor)) {
      others_udpv4 = false;
    }
  }
  // Fast DDS 2.9's builtin transports are SHM and UDPv4.
  if (qos.transport().use_builtin_transports && !shm) shm = std::make_shared<frtps::SharedMemTransportDescriptor>();
  return shm;
}

}  // namespace

bool UseFreshShmPort(fdds::DomainParticipantQos& qos) {
  bool others_udpv4 = false;
  const auto shm = ShmTransport(qos, others_udpv4);
  auto& wire = qos.wire_protocol();
  if (!shm || !others_udpv4 || !wire.default_unicast_locator_list.empty() ||
      !wire.default_multicast_locator_list.empty()) {
    return false;
  }
  // The transport object only formats the locator (host id in the address);
  // it opens nothing until init().
  const std::unique_ptr<frtps::TransportInterface> transport(shm->create_transport());
  const std::uint32_t port = kFirstFreshShmPort + RandomBits() % (0x7fffffffu - kFirstFreshShmPort);
  LocatorList_t shm_locators;
  if (!transport || !transport->getDefaultUnicastLocators(shm_locators, port) || shm_locators.empty()) return false;
  for (const Locator_t& locator : shm_locators) wire.default_unicast_locator_list.push_back(locator);
  // Port 0 and the any-address: Fast DDS fills in the well-known port and the
  // allowed interfaces, as it does when it chooses the locators itself.
  Locator_t udp;
  udp.kind = LOCATOR_KIND_UDPv4;
  udp.port = 0;
  IPLocator::setIPv4(udp, 0, 0, 0, 0);
  wire.default_unicast_locator_list.push_back(udp);
  return true;
}

fdds::DomainParticipant* CreateFreshParticipant(int domain, fdds::DomainParticipantQos qos,
                                                fdds::DomainParticipantListener* listener) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  // Created disabled: Fast DDS has computed the prefix it would use, and the
  // QoS may still change before enable().
  fdds::DomainParticipantFactoryQos factory_qos;
  factory->get_qos(factory_qos);
  const bool autoenable = factory_qos.entity_factory().autoenable_created_entities;
  factory_qos.entity_factory().autoenable_created_entities = false;
  factory->set_qos(factory_qos);
  fdds::DomainParticipant* participant = factory->create_participant(static_cast<fdds::DomainId_t>(domain), qos, listener,
                                                                         fdds::StatusMask::none());
  factory_qos.entity_factory().autoenable_created_entities = autoenable;
  factory->set_qos(factory_qos);
  if (participant == nullptr) return nullptr;

  auto prefix = participant->guid().guidPrefix;
  const std::uint32_t bits = RandomBits();
  for (int i = 0; i < 4; ++i) prefix.value[8 + i] = static_cast<eprosima::fastrtps::rtps::octet>(bits >> (8 * i));
  qos.wire_protocol().prefix = prefix;
  if (participant->set_qos(qos) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ||
      participant->enable() != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    factory->delete_participant(participant);
    return nullptr;
  }
  return participant;
}

}  // namespace lamas::dds
