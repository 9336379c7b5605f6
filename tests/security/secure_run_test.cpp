// A full run with the secure profile (deploy/security/: PKI-DH, signed
// governance and per-role permissions, AES-GCM): every process authenticates
// with its role's certificate, and the lockstep table is still bit-identical
// to the in-process one.
#include <gtest/gtest.h>

#include "tests/net/net_support.hpp"
#include "tests/security/security_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;

TEST(SecureRun, FullLockstepRunCompletesWithTheInProcessTable) {
  const std::string flags = QuickRunFlags(/*episodes=*/15, /*seed=*/31);
  const std::string train = TrainSummary(flags);
  const auto launch = Launch(flags + " --mode lockstep --walkers 2 --secure " + TestKeys().lamas);
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train, "table_sha256"));
  EXPECT_EQ(JsonField(launch.out, "la_updates"), JsonField(train, "la_updates"));
  EXPECT_EQ(JsonField(launch.out, "store_rejected"), "0");
}

// Without a DIR, launch makes fresh keys for the run in OUT/security.
TEST(SecureRun, LaunchSecureWithoutDirMakesItsOwnKeys) {
  lamas::testing::TempDir out;
  const auto launch = Launch(QuickRunFlags(3, 32) + " --mode lockstep --walkers 1 --secure --out " + out.path());
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  EXPECT_FALSE(lamas::testing::ReadText(out.path() + "/security/store/cert.pem").empty());
  EXPECT_NE(lamas::testing::ReadText(out.path() + "/logs/store.log").find("applied"), std::string::npos);
}

}  // namespace
}  // namespace lamas::net::testing
