// File: report_history.hpp
// EpisodeReport's durable history: what a late reader gets, and what a resumed
// referee sends again. The QoS tables of the DDS layer (common/dds/qos.cpp) and
// of the simulator (common/sim/topic_qos.cpp) read it; nothing else is here so
// that both can.
#pragma once

namespace lamas::protocol {

inline constexpr int kEpisodeReportHistory = 256;

}  // namespace lamas::protocol
