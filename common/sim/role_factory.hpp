// File: role_factory.hpp
// Builds the roles the simulator hosts, one per process incarnation. The
// default builds the real machines of common/protocol/machines.hpp; the
// planted-defect tests (tests/sim/planted_defects_test.cpp) pass a factory
// whose machines are subclasses with a defect behind a protected seam.
//
//   class ForgetfulStore : public protocol::StoreMachine { ... };
//   struct Planted : RoleFactory {
//     std::unique_ptr<protocol::StoreMachine> store(protocol::StoreConfig c) const override {
//       return std::make_unique<ForgetfulStore>(std::move(c));
//     }
//   };
#pragma once

#include <memory>

#include "common/protocol/machines.hpp"

namespace lamas::sim {

class RoleFactory {
 public:
  virtual ~RoleFactory() = default;
  virtual std::unique_ptr<protocol::RefereeMachine> referee(protocol::RefereeConfig config) const;
  virtual std::unique_ptr<protocol::StoreMachine> store(protocol::StoreConfig config) const;
  virtual std::unique_ptr<protocol::AgentMachine> agent(protocol::AgentConfig config) const;
  virtual std::unique_ptr<protocol::WalkerMachine> walker(protocol::WalkerConfig config) const;
};

}  // namespace lamas::sim
