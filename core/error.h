#pragma once
// Error vocabulary shared by every library.
//
// - ft::InputError: bad user input (a file, a flag, a config field). Tools map it to exit code 2.
// - ft::IoError: the file system failed us (cannot open, write or rename).
// - ft::InternalError: a broken invariant, raised by FT_CHECK. It is a bug, never user error.
// Libraries throw; only tools/ mains catch (once) and turn the error into an exit code.
#include <sstream>
#include <stdexcept>
#include <string>

namespace ft {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  using Error::Error;
};

class IoError : public Error {
 public:
  using Error::Error;
};

class InternalError : public Error {
 public:
  using Error::Error;
};

namespace internal {
[[noreturn]] void ThrowCheckFailure(const char* condition, const char* file, int line,
                                    const std::string& message);
}  // namespace internal

}  // namespace ft

// Always-on invariant checks (also in Release builds); they throw ft::InternalError.
//   FT_CHECK(n > 0);
//   FT_CHECK_MSG(n > 0, "n = " << n);
#define FT_CHECK(cond)                                                             \
  do {                                                                             \
    if (!(cond)) ::ft::internal::ThrowCheckFailure(#cond, __FILE__, __LINE__, ""); \
  } while (0)

#define FT_CHECK_MSG(cond, stream_expr)                                                 \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::ostringstream ft_check_os_;                                                  \
      ft_check_os_ << stream_expr;                                                      \
      ::ft::internal::ThrowCheckFailure(#cond, __FILE__, __LINE__, ft_check_os_.str()); \
    }                                                                                   \
  } while (0)
