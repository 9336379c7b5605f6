// File: reader.hpp
// A typed, move-only DataReader (style anchor 10). take() drains everything
// available: the DATA_AVAILABLE status that wakes a WaitSetLoop is cleared by
// any take, so samples left behind would not wake the loop again.
//
//   lamas::dds::Reader<lamas::wire::ReinforcementBatch> batches(topic);
//   loop.attach(batches);
//   if (loop.wait(timeout).contains(batches))
//     for (const auto& batch : batches.take()) Apply(batch);
#pragma once

#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/dds/participant.hpp"

namespace lamas::dds {
namespace detail {

struct ReaderDeleter {
  std::shared_ptr<TopicCore> topic;
  void operator()(eprosima::fastdds::dds::DataReader* reader) const;
};
using ReaderPtr = std::unique_ptr<eprosima::fastdds::dds::DataReader, ReaderDeleter>;

ReaderPtr MakeReader(const std::shared_ptr<TopicCore>& topic,
                     const eprosima::fastdds::dds::DataReaderQos& qos);
// True when `qos` asks for writer liveliness (a finite lease).
bool WatchesLiveliness(const eprosima::fastdds::dds::DataReaderQos& qos);
// take_next_sample(): true while a sample (valid or not) was taken.
bool TakeNext(eprosima::fastdds::dds::DataReader& reader, void* sample,
              eprosima::fastdds::dds::SampleInfo& info);
bool WaitForMatch(eprosima::fastdds::dds::DataReader& reader, int count,
                  std::chrono::milliseconds timeout);
// Reads (and resets) the liveliness status: the handle of the last writer that
// lost liveliness since the previous call, or nullopt when none did.
std::optional<eprosima::fastdds::dds::InstanceHandle_t> TakeLostWriter(
    eprosima::fastdds::dds::DataReader& reader);

}  // namespace detail

// One taken sample with what DDS says about where it came from. An invalid
// sample (valid == false) carries no data (default-constructed; Fast DDS 2.9
// cannot return a key) and reports one of:
// * an instance a writer disposed or unregistered: alive == false, `instance` set;
// * a writer whose liveliness lease expired (it died or stalled): alive ==
//   false, `publication` = that writer, `instance` nil. Fast DDS 2.9 changes
//   the instance state silently then, so this comes from the liveliness status,
//   which names only the LAST writer lost since the previous take: a service
//   maps `publication` of earlier valid samples to its walker and also ages out
//   walkers whose heartbeats stopped.
template <class T>
struct Sample {
  T data;
  bool valid = false;
  bool alive = true;
  eprosima::fastdds::dds::InstanceHandle_t instance;
  eprosima::fastdds::dds::InstanceHandle_t publication;  // the writer
};

// The untyped half, so a WaitSetLoop can hold readers of any type.
class ReaderBase {
 public:
  eprosima::fastdds::dds::DataReader& native() const { return *reader_; }
  // True once at least `count` writers are matched (false after `timeout`).
  bool wait_for_writers(int count, std::chrono::milliseconds timeout) const {
    return detail::WaitForMatch(*reader_, count, timeout);
  }

 protected:
  ReaderBase(const std::shared_ptr<detail::TopicCore>& topic,
             const eprosima::fastdds::dds::DataReaderQos& qos)
      : reader_(detail::MakeReader(topic, qos)), watches_liveliness_(detail::WatchesLiveliness(qos)) {}

  // The lost writer since the last call (always nullopt without a lease).
  std::optional<eprosima::fastdds::dds::InstanceHandle_t> take_lost_writer() {
    return watches_liveliness_ ? detail::TakeLostWriter(*reader_) : std::nullopt;
  }

 private:
  detail::ReaderPtr reader_;
  bool watches_liveliness_;
};

template <class T>
class Reader : public ReaderBase {
 public:
  static constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();

  explicit Reader(const Topic<T>& topic) : Reader(topic, PolicyFor(topic.kind())) {}
  Reader(const Topic<T>& topic, const TopicPolicy& policy)
      : ReaderBase(topic.core(), ReaderQos(policy)) {}

  // Takes up to `max` samples and returns the valid ones, oldest first.
  std::vector<T> take(std::size_t max = kAll) {
    take_lost_writer();  // consumed so the WaitSetLoop does not spin on it
    std::vector<T> out;
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    for (std::size_t n = 0; n < max && detail::TakeNext(native(), &sample, info); ++n) {
      if (info.valid_data) out.push_back(std::move(sample));
    }
    return out;
  }

  // Takes up to `max` samples, invalid ones (instance-state changes and lost
  // writers, see Sample) included.
  std::vector<Sample<T>> take_samples(std::size_t max = kAll) {
    std::vector<Sample<T>> out;
    if (const auto lost = take_lost_writer()) {
      out.emplace_back();
      out.back().alive = false;
      out.back().publication = *lost;
    }
    Sample<T> sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (out.size() < max && detail::TakeNext(native(), &sample.data, info)) {
      sample.valid = info.valid_data;
      sample.alive = info.instance_state == eprosima::fastdds::dds::ALIVE_INSTANCE_STATE;
      sample.instance = info.instance_handle;
      sample.publication = info.publication_handle;
      if (!sample.valid) sample.data = T();
      out.push_back(std::move(sample));
      sample = Sample<T>();
    }
    return out;
  }
};

}  // namespace lamas::dds
