// ReinforcementBatchType (common/dds/batch_type.hpp): the history's key object
// gets only the key, with the instance handle of the whole sample; every other
// sample decodes whole.
#include "common/dds/batch_type.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

namespace lamas::dds {
namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

wire::ReinforcementBatch Batch() {
  wire::ReinforcementBatch batch;
  batch.source("walker-3");
  batch.role(wire::SOURCE_ROLE_WALKER);
  batch.run_id(77);
  batch.step(12);
  batch.batch(5);
  for (std::uint32_t k = 0; k < 2048; ++k) {
    wire::Reinforcement r;
    r.automaton(k * 3);
    r.action(static_cast<std::uint8_t>(k % 4));
    r.beta(static_cast<double>(k) / 2048.0);
    batch.reinforcements().push_back(r);
  }
  return batch;
}

SerializedPayload_t Serialized(ReinforcementBatchType& type, wire::ReinforcementBatch& batch) {
  SerializedPayload_t payload(type.getSerializedSizeProvider(&batch)());
  EXPECT_TRUE(type.serialize(&batch, &payload));
  return payload;
}

TEST(ReinforcementBatchType, TheHistorysKeyObjectGetsOnlyTheKeyAndTheSameInstanceHandle) {
  ReinforcementBatchType type;
  wire::ReinforcementBatch batch = Batch();
  SerializedPayload_t payload = Serialized(type, batch);

  void* key_object = type.createData();
  ASSERT_TRUE(type.is_key_object(key_object));
  ASSERT_TRUE(type.deserialize(&payload, key_object));
  auto& key_only = *static_cast<wire::ReinforcementBatch*>(key_object);
  EXPECT_EQ(key_only.source().to_string(), "walker-3");
  EXPECT_TRUE(key_only.reinforcements().empty());  // not decoded
  EXPECT_EQ(key_only.run_id(), 0u);

  InstanceHandle_t from_key;
  InstanceHandle_t from_sample;
  ASSERT_TRUE(type.getKey(key_object, &from_key));
  ASSERT_TRUE(type.getKey(&batch, &from_sample));
  EXPECT_EQ(from_key, from_sample);
  type.deleteData(key_object);
  EXPECT_FALSE(type.is_key_object(key_object));
}

TEST(ReinforcementBatchType, EveryOtherSampleDecodesWhole) {
  ReinforcementBatchType type;
  wire::ReinforcementBatch batch = Batch();
  SerializedPayload_t payload = Serialized(type, batch);
  void* key_object = type.createData();  // a history exists meanwhile

  wire::ReinforcementBatch taken;
  ASSERT_TRUE(type.deserialize(&payload, &taken));
  EXPECT_EQ(taken, batch);
  EXPECT_EQ(taken.reinforcements().size(), 2048u);
  type.deleteData(key_object);
}

}  // namespace
}  // namespace lamas::dds
