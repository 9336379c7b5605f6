// File: batch_type.hpp
// The type support of lamas/reinforcement (ReinforcementBatch) with one change
// to the generated one. A Fast DDS 2.9.1 writer sends a keyed sample's key
// hash only to readers that ask for inline QoS (and Cyclone DDS does not match
// such readers), so a reader finds a received batch's instance by decoding the
// whole sample into its history's key object, on the receive thread, before
// take() decodes it again: 11% of the store's CPU on the 16x16 grid, where a
// batch then held 2048 reinforcements (kWalkerBatchSize now). Here the key
// object (the one sample the history makes with createData) gets only the
// key, `source`, the IDL's first member; every other sample decodes as
// generated.
#pragma once

#include <mutex>
#include <vector>

#include "lamas_wirePubSubTypes.h"

namespace lamas::dds {

class ReinforcementBatchType : public wire::ReinforcementBatchPubSubType {
 public:
  void* createData() override;
  void deleteData(void* data) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;

  // Whether `data` came from createData (a history's key object).
  bool is_key_object(const void* data);

 private:
  std::mutex mutex_;
  std::vector<const void*> key_objects_;
};

}  // namespace lamas::dds
