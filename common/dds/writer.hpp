// File: writer.hpp
// A typed, move-only DataWriter (style anchor 10). QoS comes from the table in
// qos.hpp by the topic's kind, or from an explicit TopicPolicy (benchmark).
//
//   lamas::dds::Writer<lamas::wire::AutomatonShard> writer(shards);
//   writer.wait_for_readers(1, std::chrono::seconds(5));
//   if (!writer.write(shard)) { /* keep-all history full for kMaxBlocking: retry */ }
#pragma once

#include <chrono>
#include <memory>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "common/dds/participant.hpp"

namespace lamas::dds {
namespace detail {

struct WriterDeleter {
  std::shared_ptr<TopicCore> topic;
  void operator()(eprosima::fastdds::dds::DataWriter* writer) const;
};
using WriterPtr = std::unique_ptr<eprosima::fastdds::dds::DataWriter, WriterDeleter>;

WriterPtr MakeWriter(const std::shared_ptr<TopicCore>& topic,
                     const eprosima::fastdds::dds::DataWriterQos& qos);
// write() on a native writer: false on TIMEOUT / OUT_OF_RESOURCES, throws
// DdsError on any other failure.
bool Write(eprosima::fastdds::dds::DataWriter& writer, void* sample);
// Polls the matched status until `count` endpoints match or `timeout` passes.
bool WaitForMatch(eprosima::fastdds::dds::DataWriter& writer, int count,
                  std::chrono::milliseconds timeout);

}  // namespace detail

template <class T>
class Writer {
 public:
  explicit Writer(const Topic<T>& topic) : Writer(topic, PolicyFor(topic.kind())) {}
  Writer(const Topic<T>& topic, const TopicPolicy& policy)
      : writer_(detail::MakeWriter(topic.core(), WriterQos(policy))) {}

  // True when the sample was accepted; false when a reliable keep-all history
  // stayed full for kMaxBlocking (the readers are slow or gone).
  bool write(const T& sample) { return detail::Write(*writer_, const_cast<T*>(&sample)); }

  // True once at least `count` readers are matched (false after `timeout`).
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) const {
    return detail::WaitForMatch(*writer_, count, timeout);
  }

  eprosima::fastdds::dds::DataWriter& native() const { return *writer_; }

 private:
  detail::WriterPtr writer_;
};

}  // namespace lamas::dds
