#include "common/dds/batch_type.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <algorithm>
#include <string>

namespace lamas::dds {

void* ReinforcementBatchType::createData() {
  void* data = wire::ReinforcementBatchPubSubType::createData();
  const std::lock_guard lock(mutex_);
  key_objects_.push_back(data);
  return data;
}

void ReinforcementBatchType::deleteData(void* data) {
  {
    const std::lock_guard lock(mutex_);
    std::erase(key_objects_, data);
  }
  wire::ReinforcementBatchPubSubType::deleteData(data);
}

bool ReinforcementBatchType::is_key_object(const void* data) {
  const std::lock_guard lock(mutex_);
  return std::find(key_objects_.begin(), key_objects_.end(), data) != key_objects_.end();
}

bool ReinforcementBatchType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                                         void* data) {
  if (!is_key_object(data)) return wire::ReinforcementBatchPubSubType::deserialize(payload, data);
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    std::string source;
    cdr >> source;  // the first member, as the generated deserialize reads it
    static_cast<wire::ReinforcementBatch*>(data)->source() = source.c_str();
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

}  // namespace lamas::dds
