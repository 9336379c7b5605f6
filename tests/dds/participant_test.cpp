// Entity construction: profile resolution, bad input as a UsageError (a
// refusal, exit 2) with a message naming the culprit and its flag, an entity
// that cannot be created as a DdsError (a RuntimeFailure, exit 3), and
// ownership that does not depend on destruction order.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "common/dds/dds_error.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

namespace fs = std::filesystem;

const std::string kLoopback = fs::canonical(LAMAS_SOURCE_DIR "/deploy/profiles/loopback.xml");

// Runs `body` and returns the message of the `Error` it threw ("" if none).
template <class Error, class Body>
std::string ErrorOf(Body body) {
  try {
    body();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}
template <class Body>
std::string UsageErrorOf(Body body) { return ErrorOf<UsageError>(body); }

class ProfileTest : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv(std::string(kProfileEnvVar).c_str()); }
  void TearDown() override { ::unsetenv(std::string(kProfileEnvVar).c_str()); }
};

TEST_F(ProfileTest, WithoutFlagOrEnvironmentTheShippedLoopbackProfileIsUsed) {
  const ProfileSelection selection = ResolveProfile();
  EXPECT_EQ(selection.file, kLoopback);
  EXPECT_EQ(selection.name, kProfileName);
}

TEST_F(ProfileTest, TheEnvironmentVariableOverridesTheDefaultAndTheFlagOverridesBoth) {
  const fs::path other = fs::temp_directory_path() / ("lamas-profile-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(other) << "<dds/>";
  ::setenv(std::string(kProfileEnvVar).c_str(), ("custom@" + other.string()).c_str(), 1);

  const ProfileSelection from_env = ResolveProfile();
  const ProfileSelection from_flag = ResolveProfile(kLoopback);
  fs::remove(other);

  EXPECT_EQ(from_env.file, fs::canonical(fs::temp_directory_path()) / other.filename());
  EXPECT_EQ(from_env.name, "custom");
  EXPECT_EQ(from_flag.file, kLoopback);
}

TEST_F(ProfileTest, AMissingProfileFileIsAUsageErrorNamingTheFileAndItsSource) {
  const std::string message = UsageErrorOf([] { ResolveProfile("/nonexistent/x.xml"); });
  EXPECT_NE(message.find("/nonexistent/x.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("--dds-profile"), std::string::npos) << message;
}

TEST_F(ProfileTest, AnEmptyNameBeforeTheAtSignIsAUsageError) {
  EXPECT_NE(UsageErrorOf([] { ParseProfileSpec("@file.xml"); }), "");
  EXPECT_NE(UsageErrorOf([] { ParseProfileSpec("name@"); }), "");
}

TEST_F(ProfileTest, AnUnknownProfileNameIsAUsageErrorNamingIt) {
  const std::string message =
      UsageErrorOf([] { Participant p(testing::ProcessDomain(), ProfileSelection{kLoopback, "nope"}); });
  EXPECT_NE(message.find("'nope'"), std::string::npos) << message;
}

// LAMAS_DDS_LOG chooses Fast DDS's log level; a value it does not know is
// refused by name, and a known one gives a working participant.
TEST(Participant, AnUnknownLamasDdsLogLevelIsAUsageErrorNamingTheVariableAndValue) {
  ::setenv("LAMAS_DDS_LOG", "loud", 1);
  const std::string message = UsageErrorOf([] { Participant p(testing::ProcessDomain()); });
  ::setenv("LAMAS_DDS_LOG", "error", 1);
  const std::string accepted = UsageErrorOf([] { Participant p(testing::ProcessDomain()); });
  ::unsetenv("LAMAS_DDS_LOG");
  EXPECT_NE(message.find("LAMAS_DDS_LOG='loud'"), std::string::npos) << message;
  EXPECT_EQ(accepted, "");
}

TEST(Participant, ADomainIdOutsideTheUdpPortRangeIsAUsageError) {
  const std::string message = UsageErrorOf([] { Participant p(kMaxDomainId + 1); });
  EXPECT_NE(message.find(std::to_string(kMaxDomainId + 1)), std::string::npos) << message;
  EXPECT_NE(UsageErrorOf([] { Participant p(-1); }), "");
}

TEST(Participant, ASecondTopicOfTheSameNameIsARuntimeDdsError) {
  Participant participant(testing::ProcessDomain());
  Topic<wire::Tick> first(participant);
  EXPECT_NE(ErrorOf<DdsError>([&] { Topic<wire::Tick> second(participant); }), "");
}

TEST(Participant, AKeyedTypeUnderAnUnkeyedQosKindIsAContractViolation) {
  Participant participant(testing::ProcessDomain());
  EXPECT_THROW(Topic<wire::AutomatonShard>(participant, "lamas/x", TopicKind::kTick),
               ContractViolation);
}

// Writers and readers keep their topic and participant alive: dropping the
// Participant object first does not break them, and nothing leaks after.
TEST(Participant, WritersAndReadersWorkAfterTheParticipantObjectIsGone) {
  std::optional<Participant> participant(std::in_place, testing::ProcessDomain());
  std::optional<Topic<wire::Tick>> topic(std::in_place, *participant);
  Writer<wire::Tick> writer(*topic);
  Reader<wire::Tick> reader(*topic);
  topic.reset();
  participant.reset();

  ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
  wire::Tick tick;
  tick.step(3);
  ASSERT_TRUE(writer.write(tick));
  const auto got = testing::Collect(reader, [](const auto& g) { return !g.empty(); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].step(), 3u);
}

TEST(Participant, MovedEntitiesKeepWorking) {
  Participant participant(testing::ProcessDomain());
  Topic<wire::Tick> topic(participant);
  Writer<wire::Tick> first_writer(topic);
  Reader<wire::Tick> first_reader(topic);
  Writer<wire::Tick> writer(std::move(first_writer));
  Reader<wire::Tick> reader(std::move(first_reader));

  ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
  ASSERT_TRUE(writer.write(wire::Tick()));
  EXPECT_EQ(testing::Collect(reader, [](const auto& g) { return !g.empty(); }).size(), 1u);
}

}  // namespace
}  // namespace lamas::dds
