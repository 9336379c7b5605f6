// lamas-store: the automata store, single writer of the probability table
// (common/net/automata_store.hpp).
#include "common/net/automata_store.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lamas-store: the automata store of a networked lamas run (the table's single writer)"};
  lamas::net::StoreOptions options;
  lamas::net::AddStoreFlags(app, options);
  return lamas::net::ServiceMain("lamas-store", app, argc, argv, [&](lamas::net::StopSource& stop) {
    return lamas::net::AutomataStore(options, stop).run();
  });
}
