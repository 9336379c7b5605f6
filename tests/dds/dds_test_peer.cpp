// The other process of the multi-process DDS tests (two_process_test.cpp,
// discovery_server_test.cpp). The participant uses the default profile
// resolution (LAMAS_DDS_PROFILE or loopback.xml).
//   dds_test_peer shard-writer DOMAIN SHARDS   publish SHARDS durable shards, serve until SIGTERM
//   dds_test_peer shard-reader DOMAIN SHARDS   print "got SHARDS" once it has them all
//   dds_test_peer heartbeat DOMAIN WALKER      heartbeat every 100 ms until SIGTERM
//   dds_test_peer check-profile - SPEC         load profile SPEC only; print "ok"
//   dds_test_peer udp-buffer - SPEC            print the receiveBufferSize profile SPEC
//                                              asks for (socket_buffers.hpp), or "shm"
// Writers print "ready" once they have written; on SIGTERM every role prints
// "shm <file>" for each /dev/shm file it had mapped, destroys its entities and
// prints "done". Errors print "error: <message>" and exit 1.
#include <cstdlib>
#include <functional>
#include <iostream>
#include <optional>
#include <set>
#include <string>

#include "common/dds/profile.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/signal_stop.hpp"
#include "common/dds/socket_buffers.hpp"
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

int Run(const std::string& role, const std::string& domain_arg, const std::string& arg,
        dds::WaitSetLoop& loop) {
  if (role == "check-profile") {
    dds::LoadProfile(dds::ResolveProfile(arg));
    std::cout << "ok" << std::endl;
    return 0;
  }
  if (role == "udp-buffer") {
    const std::optional<std::uint64_t> asked =
        dds::ProfileUdpReceiveBuffer(dds::ResolveProfile(arg));
    std::cout << (asked ? std::to_string(*asked) : "shm") << std::endl;
    return 0;
  }
  const int domain = std::stoi(domain_arg);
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
    } else if (role == "shard-reader") {
      dds::Topic<wire::AutomatonShard> topic(participant);
      dds::Reader<wire::AutomatonShard> reader(topic);
      const std::size_t wanted = std::stoul(arg);
      loop.attach(reader);
      std::set<std::uint32_t> ids;
      while (ids.size() < wanted && !loop.wait(100ms).stopped) {
        for (const auto& shard : reader.take()) ids.insert(shard.shard());
      }
      std::cout << "got " << ids.size() << std::endl;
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
    std::cerr << "usage: dds_test_peer shard-writer|shard-reader|heartbeat|check-profile DOMAIN ARG\n";
    return 2;
  }
  lamas::dds::WaitSetLoop loop;
  lamas::dds::SignalStop signals([&] { loop.stop(); });
  try {
    return lamas::Run(argv[1], argv[2], argv[3], loop);
  } catch (const std::exception& error) {
    std::cout << "error: " << error.what() << std::endl;
    return 1;
  }
}
