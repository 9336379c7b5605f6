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
// take_next_sample(): true while a sample (valid or not) was taken.
bool TakeNext(eprosima::fastdds::dds::DataReader& reader, void* sample,
              eprosima::fastdds::dds::SampleInfo& info);
bool WaitForMatch(eprosima::fastdds::dds::DataReader& reader, int count,
                  std::chrono::milliseconds timeout);

}  // namespace detail

// One taken sample with what DDS says about its instance. An invalid sample
// (valid == false) only reports an instance-state change, e.g. alive == false
// when every writer of the instance is gone (its lease expired); its `data` is
// default-constructed (Fast DDS 2.9 cannot return the key), so keyed readers
// that care map `instance` to the key from earlier valid samples.
template <class T>
struct Sample {
  T data;
  bool valid = false;
  bool alive = true;
  eprosima::fastdds::dds::InstanceHandle_t instance;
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
      : reader_(detail::MakeReader(topic, qos)) {}

 private:
  detail::ReaderPtr reader_;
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
    std::vector<T> out;
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    for (std::size_t n = 0; n < max && detail::TakeNext(native(), &sample, info); ++n) {
      if (info.valid_data) out.push_back(std::move(sample));
    }
    return out;
  }

  // Takes up to `max` samples, invalid ones (instance-state changes) included.
  std::vector<Sample<T>> take_samples(std::size_t max = kAll) {
    std::vector<Sample<T>> out;
    Sample<T> sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (out.size() < max && detail::TakeNext(native(), &sample.data, info)) {
      sample.valid = info.valid_data;
      sample.alive = info.instance_state == eprosima::fastdds::dds::ALIVE_INSTANCE_STATE;
      sample.instance = info.instance_handle;
      if (!sample.valid) sample.data = T();
      out.push_back(std::move(sample));
      sample = Sample<T>();
    }
    return out;
  }
};

}  // namespace lamas::dds
