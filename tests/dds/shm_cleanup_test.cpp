// Destroying the entity wrappers releases everything: the /dev/shm segments,
// ports, lock files and port semaphores this process's participants used are
// removed (loopback-shm.xml; the default profile uses no shared memory).
#include <gtest/gtest.h>

#include "common/dds/dds_error.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas::dds {
namespace {

// The default profile has no shared memory; these tests need its SHM variant.
const ProfileSelection kShmProfile{LAMAS_SOURCE_DIR "/deploy/profiles/loopback-shm.xml"};

TEST(ShmCleanup, DestroyedParticipantsLeaveNoFastDdsFilesInDevShm) {
  std::set<std::string> used;
  {
    Participant a(testing::ProcessDomain(), kShmProfile);
    Participant b(testing::ProcessDomain(), kShmProfile);
    Topic<wire::AutomatonShard> topic_a(a);
    Topic<wire::AutomatonShard> topic_b(b);
    Writer<wire::AutomatonShard> writer(topic_a);
    Reader<wire::AutomatonShard> reader(topic_b);
    ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
    for (std::uint32_t s = 0; s < 12; ++s) ASSERT_TRUE(writer.write(testing::MakeShard(s, 1)));
    ASSERT_EQ(testing::Collect(reader, [](const auto& g) { return g.size() >= 12; }).size(), 12u);
    used = testing::WithCompanionFiles(testing::MappedShmFiles());
    ASSERT_FALSE(testing::ExistingFiles(used).empty()) << "SHM unused: this test checks nothing";
  }
  const auto left = testing::ExistingFiles(used);
  EXPECT_TRUE(left.empty()) << "left behind: " << *left.begin();
}

// Constructors that throw part-way (a duplicate topic after its type was
// registered; a writer Fast DDS refuses for inconsistent QoS) leave an entity
// tree that still tears down completely.
TEST(ShmCleanup, FailedConstructionsLeaveNothingBehind) {
  std::set<std::string> used;
  {
    Participant participant(testing::ProcessDomain(), kShmProfile);
    Topic<wire::Tick> topic(participant);
    EXPECT_THROW(Topic<wire::Tick>{participant}, DdsError);
    auto inconsistent = WriterQos(TopicKind::kTick);
    inconsistent.liveliness().lease_duration = ToDuration(std::chrono::seconds(1));
    inconsistent.liveliness().announcement_period = ToDuration(std::chrono::seconds(2));
    EXPECT_THROW(detail::MakeWriter(topic.core(), inconsistent), DdsError);
    Writer<wire::Tick> writer(topic);  // the tree is still usable
    Reader<wire::Tick> reader(topic);
    ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
    used = testing::WithCompanionFiles(testing::MappedShmFiles());
    ASSERT_FALSE(testing::ExistingFiles(used).empty()) << "SHM unused: this test checks nothing";
  }
  const auto left = testing::ExistingFiles(used);
  EXPECT_TRUE(left.empty()) << "left behind: " << *left.begin();
}

}  // namespace
}  // namespace lamas::dds
