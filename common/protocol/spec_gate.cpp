#include "common/protocol/spec_gate.hpp"

namespace lamas::protocol {

bool IsFinalReport(const RunSpec& spec, const wire::EpisodeReport& report) {
  return report.run_id() == spec.run_id && static_cast<std::int64_t>(report.episode()) + 1 >= spec.config.episodes;
}

}  // namespace lamas::protocol
