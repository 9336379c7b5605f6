#include "common/dds/dds_error.hpp"

namespace lamas::dds {

std::string ReturnCodeName(const ReturnCode& code) {
  switch (code()) {
    case ReturnCode::RETCODE_OK: return "RETCODE_OK";
    case ReturnCode::RETCODE_ERROR: return "RETCODE_ERROR";
    case ReturnCode::RETCODE_UNSUPPORTED: return "RETCODE_UNSUPPORTED";
    case ReturnCode::RETCODE_BAD_PARAMETER: return "RETCODE_BAD_PARAMETER";
    case ReturnCode::RETCODE_PRECONDITION_NOT_MET: return "RETCODE_PRECONDITION_NOT_MET";
    case ReturnCode::RETCODE_OUT_OF_RESOURCES: return "RETCODE_OUT_OF_RESOURCES";
    case ReturnCode::RETCODE_NOT_ENABLED: return "RETCODE_NOT_ENABLED";
    case ReturnCode::RETCODE_IMMUTABLE_POLICY: return "RETCODE_IMMUTABLE_POLICY";
    case ReturnCode::RETCODE_INCONSISTENT_POLICY: return "RETCODE_INCONSISTENT_POLICY";
    case ReturnCode::RETCODE_ALREADY_DELETED: return "RETCODE_ALREADY_DELETED";
    case ReturnCode::RETCODE_TIMEOUT: return "RETCODE_TIMEOUT";
    case ReturnCode::RETCODE_NO_DATA: return "RETCODE_NO_DATA";
    case ReturnCode::RETCODE_ILLEGAL_OPERATION: return "RETCODE_ILLEGAL_OPERATION";
    case ReturnCode::RETCODE_NOT_ALLOWED_BY_SECURITY: return "RETCODE_NOT_ALLOWED_BY_SECURITY";
    default: return "return code " + std::to_string(code());
  }
}

void CheckReturn(const ReturnCode& code, const std::string& action) {
  if (code != ReturnCode::RETCODE_OK) {
    throw DdsError("cannot " + action + ": " + ReturnCodeName(code));
  }
}

}  // namespace lamas::dds
