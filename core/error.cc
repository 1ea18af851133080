#include "core/error.h"

namespace ft::internal {

void ThrowCheckFailure(const char* condition, const char* file, int line,
                       const std::string& message) {
  std::ostringstream os;
  os << "internal check failed: " << condition << " at " << file << ":" << line;
  if (!message.empty()) os << ": " << message;
  throw InternalError(os.str());
}

}  // namespace ft::internal
