// File: dds_error.hpp
// Failures of the DDS layer. Creating a DDS entity fails for reasons a user can
// fix (a missing or broken XML profile, a domain id out of range, incompatible
// QoS), so it throws DdsError, a UsageError: `main` prints the one-line message
// and exits with code 2.
//
//   auto* topic = RequireEntity(participant->create_topic(...), "topic 'lamas/tick'");
#pragma once

#include <string>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastrtps/types/TypesBase.h>

#include "common/core/error.hpp"

namespace lamas::dds {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

class DdsError : public UsageError {
 public:
  using UsageError::UsageError;
};

// "RETCODE_TIMEOUT" etc.
std::string ReturnCodeName(const ReturnCode& code);

// Throws DdsError("cannot <action>: <code>") unless `code` is RETCODE_OK.
void CheckReturn(const ReturnCode& code, const std::string& action);

// Returns `entity`, or throws DdsError("cannot create <what>; <hint>") when it is null.
template <class Entity>
Entity* RequireEntity(Entity* entity, const std::string& what) {
  if (entity == nullptr) {
    throw DdsError("cannot create " + what +
                   " (Fast DDS logged the reason above; check the XML profile, the domain id "
                   "(0-232) and the QoS)");
  }
  return entity;
}

}  // namespace lamas::dds
