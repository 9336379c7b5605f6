// The other process of the two-process DDS tests (two_process_test.cpp).
//   dds_test_peer shard-writer DOMAIN SHARDS   publish SHARDS durable shards, serve until SIGTERM
//   dds_test_peer heartbeat DOMAIN WALKER      heartbeat every 100 ms until SIGTERM
// It prints "ready" once it has written, then on SIGTERM "shm <file>" for each
// /dev/shm file it had mapped, destroys its entities, and prints "done".
#include <cstdlib>
#include <functional>
#include <iostream>
#include <set>
#include <string>

#include "common/dds/reader.hpp"
#include "common/dds/signal_stop.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/support.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas {
namespace {

using namespace std::chrono_literals;

void Serve(dds::WaitSetLoop& loop, const std::function<void()>& every_100ms) {
  while (!loop.wait(100ms).stopped) every_100ms();
}

int Run(const std::string& role, int domain, const std::string& arg, dds::WaitSetLoop& loop) {
  std::set<std::string> mapped;
  {
    dds::Participant participant(domain);
    if (role == "shard-writer") {
      dds::Topic<wire::AutomatonShard> topic(participant);
      dds::Writer<wire::AutomatonShard> writer(topic);
      const int shards = std::stoi(arg);
      for (int s = 0; s < shards; ++s) writer.write(dds::testing::MakeShard(s, /*version=*/1));
      std::cout << "ready" << std::endl;
      Serve(loop, [] {});
      mapped = dds::testing::MappedShmFiles();
    } else if (role == "heartbeat") {
      dds::Topic<wire::WalkerHeartbeat> topic(participant);
      dds::Writer<wire::WalkerHeartbeat> writer(topic);
      wire::WalkerHeartbeat beat;
      beat.walker(arg);
      writer.write(beat);
      std::cout << "ready" << std::endl;
      Serve(loop, [&] {
        beat.beat(beat.beat() + 1);
        writer.write(beat);
      });
      mapped = dds::testing::MappedShmFiles();
    } else {
      std::cerr << "unknown role " << role << "\n";
      return 2;
    }
  }
  for (const std::string& file : mapped) std::cout << "shm " << file << "\n";
  std::cout << "done" << std::endl;
  return 0;
}

}  // namespace
}  // namespace lamas

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: dds_test_peer shard-writer|heartbeat DOMAIN ARG\n";
    return 2;
  }
  lamas::dds::WaitSetLoop loop;
  lamas::dds::SignalStop signals([&] { loop.stop(); });
  try {
    return lamas::Run(argv[1], std::atoi(argv[2]), argv[3], loop);
  } catch (const std::exception& error) {
    std::cerr << "dds_test_peer: " << error.what() << "\n";
    return 1;
  }
}
