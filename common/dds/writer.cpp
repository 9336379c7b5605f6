#include "common/dds/writer.hpp"

#include "common/dds/dds_error.hpp"
#include "common/dds/poll.hpp"

namespace lamas::dds::detail {

namespace fdds = eprosima::fastdds::dds;

void WriterDeleter::operator()(fdds::DataWriter* writer) const {
  topic->owner->publisher->delete_datawriter(writer);
}

WriterPtr MakeWriter(const std::shared_ptr<TopicCore>& topic, const fdds::DataWriterQos& qos) {
  fdds::DataWriter* writer = topic->owner->publisher->create_datawriter(topic->topic, qos);
  return WriterPtr(
      RequireEntity(writer, "DDS writer on topic '" + topic->topic->get_name() + "'"),
      WriterDeleter{topic});
}

bool Write(fdds::DataWriter& writer, void* sample) {
  // The two-argument overload reports a ReturnCode; write(void*) returns only a bool.
  const ReturnCode code = writer.write(sample, fdds::InstanceHandle_t());
  if (code == ReturnCode::RETCODE_TIMEOUT ||
      code == ReturnCode::RETCODE_OUT_OF_RESOURCES) {
    return false;
  }
  CheckReturn(code, "write a sample on '" + writer.get_topic()->get_name() + "'");
  return true;
}

bool WaitForMatch(fdds::DataWriter& writer, int count, std::chrono::milliseconds timeout) {
  return PollUntil(
      [&] {
        fdds::PublicationMatchedStatus status;
        writer.get_publication_matched_status(status);
        return status.current_count >= count;
      },
      timeout);
}

}  // namespace lamas::dds::detail
