#include "common/dds/lossy_transport.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <random>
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

// Drops each message it is shown with probability percent / 100, each draw
// independent of the others: splitmix64 of a counter shared by every thread
// of the transport (its filters are called from the writers', the event and
// the receive threads), started at a random value. The test transport's own
// percentage is an accumulator that drops exactly every (100 / percent)-th
// message of a kind; a stalled run's traffic is periodic, and when a period
// holds a multiple of that many messages the same one is dropped every time:
// at 20% a lockstep run stalled for good (the referee gave up after 120 s,
// three restarts running).
class RandomDrop {
 public:
  explicit RandomDrop(int percent)
      : threshold_(percent >= 100 ? ~0ull : (~0ull / 100) * static_cast<std::uint64_t>(percent)),
        counter_(std::make_shared<std::atomic<std::uint64_t>>(std::random_device{}() |
                                                              (std::uint64_t{std::random_device{}()} << 32))) {}

  bool operator()(eprosima::fastrtps::rtps::CDRMessage_t&) const {
    std::uint64_t z = counter_->fetch_add(0x9e3779b97f4a7c15ull, std::memory_order_relaxed);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return threshold_ == ~0ull || z < threshold_;
  }

 private:
  std::uint64_t threshold_;
  std::shared_ptr<std::atomic<std::uint64_t>> counter_;
};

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
    // The percentages stay 0: the filters drop instead (RandomDrop).
    const RandomDrop drop(percent);
    lossy->drop_data_messages_filter_ = drop;
    lossy->drop_heartbeat_messages_filter_ = drop;
    lossy->drop_ack_nack_messages_filter_ = drop;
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
