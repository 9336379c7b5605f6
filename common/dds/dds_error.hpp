// File: dds_error.hpp
// Failures of the DDS layer at run time: an entity that could not be created
// or a call that failed although its configuration was accepted. DdsError is a
// RuntimeFailure: `main` prints the one-line message and exits with code 3,
// and a supervisor restarts the process. What a user can fix before anything
// is created - a missing or unparsable XML profile (--dds-profile), missing
// security files (--security), a domain id out of range - is checked first
// and refused as a UsageError (exit 2; common/dds/profile.hpp).
//
//   auto* topic = RequireEntity(participant->create_topic(...), "topic 'lamas/tick'");
#pragma once

#include <string>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastrtps/types/TypesBase.h>

#include "common/core/error.hpp"

namespace lamas::dds {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

class DdsError : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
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
