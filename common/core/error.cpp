#include "common/core/error.hpp"

namespace lamas {

void FailContract(const char* condition, const char* file, int line, const std::string& detail) {
  throw ContractViolation(std::string(file) + ":" + std::to_string(line) + ": check failed: " +
                          condition + (detail.empty() ? "" : " (" + detail + ")"));
}

}  // namespace lamas
