#include "common/sim/role_factory.hpp"

namespace lamas::sim {

std::unique_ptr<protocol::RefereeMachine> RoleFactory::referee(protocol::RefereeConfig config) const {
  return std::make_unique<protocol::RefereeMachine>(std::move(config));
}
std::unique_ptr<protocol::StoreMachine> RoleFactory::store(protocol::StoreConfig config) const {
  return std::make_unique<protocol::StoreMachine>(std::move(config));
}
std::unique_ptr<protocol::AgentMachine> RoleFactory::agent(protocol::AgentConfig config) const {
  return std::make_unique<protocol::AgentMachine>(std::move(config));
}
std::unique_ptr<protocol::WalkerMachine> RoleFactory::walker(protocol::WalkerConfig config) const {
  return std::make_unique<protocol::WalkerMachine>(std::move(config));
}

}  // namespace lamas::sim
