#include "common/net/run_directory.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <set>

#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "lamas_wire.h"

namespace lamas::net {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

constexpr std::string_view kUserDataPrefix = "lamas-run=";

std::string Joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

std::string RunPartition(const std::string& run) { return "lamas." + run; }
std::string RunUserData(const std::string& run) { return std::string(kUserDataPrefix) + run; }

std::string FreshRunName() {
  std::random_device device;
  char text[16];
  std::snprintf(text, sizeof(text), "run-%08x", static_cast<unsigned>(device()));
  return text;
}

void CheckRunName(const std::string& run) {
  const bool ok = !run.empty() && run.size() <= 64 && std::all_of(run.begin(), run.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (!ok) throw ParameterError("--run", "must be 1 to 64 letters, digits, '-', '_' or '.', got '" + run + "'");
}

// Participant discovery, kept as participant -> run (only lamas participants
// that name a run).
class RunDirectory::Listener : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, ParticipantDiscoveryInfo&& info) override {
    const std::vector<unsigned char>& data = info.info.m_userData.data_vec();
    const std::string text(data.begin(), data.end());
    std::ostringstream key;
    key << info.info.m_guid.guidPrefix;
    std::lock_guard<std::mutex> lock(mutex_);
    switch (info.status) {
      case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
        if (text.rfind(kUserDataPrefix, 0) != 0) return;
        run_of_[key.str()] = text.substr(kUserDataPrefix.size());
        break;
      default:
        if (run_of_.erase(key.str()) == 0) return;
    }
    ++changes_;
    changed_.notify_all();
  }

  std::vector<std::string> runs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::set<std::string> names;
    for (const auto& [participant, run] : run_of_) names.insert(run);
    return {names.begin(), names.end()};
  }

  bool wait_change(std::chrono::milliseconds timeout, const StopSource& stop) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::unique_lock<std::mutex> lock(mutex_);
    const std::uint64_t seen = changes_;
    while (changes_ == seen && !stop.requested()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) return true;
      // Slices: a stop request does not notify this condition variable.
      changed_.wait_for(lock, std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(100)));
    }
    return !stop.requested();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::string> run_of_;
  std::uint64_t changes_ = 0;
};

// A participant that hears about every lamas participant. Its GameSpec
// reader (in every run's partition) is what makes a Discovery Server tell it
// of the others: a server's clients learn of the participants they share a
// topic with, and every role reads or writes GameSpec.
struct RunDirectoryParticipant {
  RunDirectoryParticipant(const NodeOptions& options, fdds::DomainParticipantListener* listener)
      : participant(Open(options, listener)), game_spec(participant), reader(game_spec) {}

  static dds::Participant Open(const NodeOptions& options, fdds::DomainParticipantListener* listener) {
    dds::Participant p(options.domain, dds::ResolveProfile(options.profile), SecurityFor(options),
                       dds::Seat{.user_data = "", .listener = listener});
    p.set_partition(RunPartition("*"));
    return p;
  }

  dds::Participant participant;
  dds::Topic<wire::GameSpec> game_spec;
  dds::Reader<wire::GameSpec> reader;
};

RunDirectory::RunDirectory(const NodeOptions& options) : listener_(std::make_unique<Listener>()) {
  participant_ = std::make_unique<RunDirectoryParticipant>(options, listener_.get());
}

// The participant goes first: no callback may reach a destroyed listener.
RunDirectory::~RunDirectory() { participant_.reset(); }

std::vector<std::string> RunDirectory::runs() const { return listener_->runs(); }

bool RunDirectory::wait_change(std::chrono::milliseconds timeout, const StopSource& stop) {
  return listener_->wait_change(timeout, stop);
}

void RefuseRunInUse(const NodeOptions& options) {
  RunDirectory directory(options);
  StopSource never;
  const auto deadline = std::chrono::steady_clock::now() + kRunProbe;
  for (;;) {
    const std::vector<std::string> runs = directory.runs();
    if (std::find(runs.begin(), runs.end(), options.run) != runs.end()) {
      throw UsageError("run '" + options.run + "' is already in use on DDS domain " + std::to_string(options.domain) +
                       "; pick another --run (runs there: " + Joined(runs) + ")");
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return;
    directory.wait_change(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now), never);
  }
}

std::string JoinOnlyRun(const NodeOptions& options, const StopSource& stop, const std::string& who,
                        std::chrono::milliseconds settle) {
  RunDirectory directory(options);
  bool said = false;
  for (;;) {
    std::vector<std::string> runs = directory.runs();
    if (runs.empty()) {
      if (!said) std::cerr << who << ": waiting for a run on DDS domain " << options.domain << " (or pass --run NAME)\n";
      said = true;
      if (!directory.wait_change(std::chrono::milliseconds(1000), stop)) return "";
      continue;
    }
    // Another run may still be on its way: the choice waits `settle`.
    const auto until = std::chrono::steady_clock::now() + settle;
    while (std::chrono::steady_clock::now() < until) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (!directory.wait_change(left, stop)) return "";
    }
    runs = directory.runs();
    if (runs.size() > 1) {
      throw UsageError(std::to_string(runs.size()) + " runs on DDS domain " + std::to_string(options.domain) + " (" +
                       Joined(runs) + "): pass --run NAME to join one");
    }
    if (runs.size() == 1) {
      std::cerr << who << ": joining run '" << runs.front() << "', the only one on DDS domain " << options.domain << "\n";
      return runs.front();
    }
  }
}

}  // namespace lamas::net
