#include "services/lamas/launch_checks.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutConsumer.hpp>
#include <fstream>
#include <memory>

#include "common/automata/probability_table.hpp"
#include "common/core/error.hpp"
#include "common/dds/profile.hpp"
#include "common/dds/socket_buffers.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/protocol/shard_view.hpp"

namespace lamas {
namespace {

// The roles whose certificates a launch's processes read.
constexpr std::string_view kLaunchRoles[] = {"store", "referee", "agent", "walker"};

// Fast DDS's own log lines (its XML parser's, in colour) are dropped while the
// launcher checks a profile: the refusal is the one line LoadProfile throws.
class QuietFastDdsLog {
 public:
  QuietFastDdsLog() { eprosima::fastdds::dds::Log::ClearConsumers(); }
  ~QuietFastDdsLog() {
    using eprosima::fastdds::dds::Log;
    Log::Flush();
    Log::RegisterConsumer(std::make_unique<eprosima::fastdds::dds::StdoutConsumer>());  // Fast DDS's default
  }
  QuietFastDdsLog(const QuietFastDdsLog&) = delete;
  QuietFastDdsLog& operator=(const QuietFastDdsLog&) = delete;
};

void CheckProfile(const std::string& spec) {
  if (spec.empty()) return;  // the embedded default, found next to the executable
  dds::ProfileSelection selection = dds::ResolveProfile(spec);
  selection.origin = "--dds-profile";
  const QuietFastDdsLog quiet;
  dds::LoadProfile(selection);  // the launcher's own progress view loads the same file
}

void CheckSecurity(const std::string& dir) {
  if (dir.empty()) return;
  for (std::string_view role : kLaunchRoles) {
    eprosima::fastdds::dds::DomainParticipantQos qos;
    dds::AddSecurityProperties({dir, std::string(role)}, qos);
  }
}

}  // namespace

void CheckLaunchInputs(const LaunchOptions& o) {
  if (o.dry_run) return;
  if (!o.out.empty()) ProveWritable(o.out);
  CheckProfile(o.profile);
  CheckSecurity(o.security);
}

std::optional<std::string> SocketBufferWarning(const MarkovGame& game, const std::string& profile) {
  const std::optional<dds::KernelSocketLimits> limits = dds::ReadKernelSocketLimits();
  if (!limits) return std::nullopt;
  dds::ProfileSelection selection = dds::ResolveProfile(profile);
  const QuietFastDdsLog quiet;
  const std::optional<std::uint64_t> asked = dds::ProfileUdpReceiveBuffer(selection);
  if (!asked) return std::nullopt;
  const ProbabilityTable table(game);
  const std::uint64_t bytes =
      protocol::ShardPayloadBytes(table.num_automata(), table.num_probabilities());
  return dds::BurstWarning(bytes, *asked, *limits);
}

std::string StripTerminalCodes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\x1b') {
      out += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '[') {  // CSI: parameters, then a byte in @..~
      i += 2;
      while (i < text.size() && !(text[i] >= '@' && text[i] <= '~')) ++i;
    }
  }
  return out;
}

std::string RoleErrorLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return StripTerminalCodes(last);
}

}  // namespace lamas
