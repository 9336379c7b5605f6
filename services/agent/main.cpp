// lamas-agent: one real agent of a networked lamas run (common/net/real_agent.hpp).
#include "common/net/real_agent.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lamas-agent: a real agent of a networked lamas run; needs only the DDS domain"};
  lamas::net::AgentOptions options;
  lamas::net::AddAgentFlags(app, options);
  return lamas::net::ServiceMain("lamas-agent", app, argc, argv, [&](lamas::net::StopSource& stop) {
    return lamas::net::RealAgent(options, stop).run();
  });
}
