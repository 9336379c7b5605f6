#include "common/dds/reader.hpp"

#include "common/dds/dds_error.hpp"
#include "common/dds/poll.hpp"

namespace lamas::dds::detail {

namespace fdds = eprosima::fastdds::dds;

void ReaderDeleter::operator()(fdds::DataReader* reader) const {
  topic->owner->subscriber->delete_datareader(reader);
}

ReaderPtr MakeReader(const std::shared_ptr<TopicCore>& topic, const fdds::DataReaderQos& qos) {
  fdds::DataReader* reader = topic->owner->subscriber->create_datareader(topic->topic, qos);
  ReaderPtr owned(RequireEntity(reader, "DDS reader on topic '" + topic->topic->get_name() + "'"),
                  ReaderDeleter{topic});
  fdds::StatusMask wake_on = fdds::StatusMask::data_available();
  if (WatchesLiveliness(qos)) wake_on << fdds::StatusMask::liveliness_changed();
  CheckReturn(owned->get_statuscondition().set_enabled_statuses(wake_on),
              "enable the wake-up statuses of a reader of '" + topic->topic->get_name() + "'");
  return owned;
}

bool WatchesLiveliness(const fdds::DataReaderQos& qos) {
  return qos.liveliness().lease_duration != eprosima::fastrtps::c_TimeInfinite;
}

std::optional<fdds::InstanceHandle_t> TakeLostWriter(fdds::DataReader& reader) {
  fdds::LivelinessChangedStatus status;
  CheckReturn(reader.get_liveliness_changed_status(status), "read a liveliness status");
  if (status.not_alive_count_change <= 0) return std::nullopt;
  return status.last_publication_handle;
}

bool TakeNext(fdds::DataReader& reader, void* sample, fdds::SampleInfo& info) {
  const ReturnCode code = reader.take_next_sample(sample, &info);
  if (code == ReturnCode::RETCODE_NO_DATA) return false;
  CheckReturn(code, "take a sample from '" + reader.get_topicdescription()->get_name() + "'");
  return true;
}

bool WaitForMatch(fdds::DataReader& reader, int count, std::chrono::milliseconds timeout) {
  return PollUntil(
      [&] {
        fdds::SubscriptionMatchedStatus status;
        reader.get_subscription_matched_status(status);
        return status.current_count >= count;
      },
      timeout);
}

}  // namespace lamas::dds::detail
