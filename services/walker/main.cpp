// lamas-walker: computes the stigmergic dummy agents of the groups the store
// assigns to it (common/net/dummy_walker.hpp).
#include "common/net/dummy_walker.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lamas-walker: a dummy walker of a networked lamas run; needs only the DDS domain"};
  lamas::net::WalkerOptions options;
  lamas::net::AddWalkerFlags(app, options);
  return lamas::net::ServiceMain("lamas-walker", app, argc, argv, [&](lamas::net::StopSource& stop) {
    return lamas::net::DummyWalker(options, stop).run();
  });
}
