// Errors every stage shares. User mistakes are InputError (exit code 2) and carry a
// location; failures while running are RunError (exit code 1). Caught only in main().
#pragma once

#include <stdexcept>
#include <string>

namespace athletics {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown (the message then names only the file)
  int column = 0;  // 1-based
};

// "FILE:LINE:COL: key.path: what is wrong and what is allowed"
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& keyPath, const std::string& what);
  const SourceLocation& where() const { return where_; }
  const std::string& keyPath() const { return keyPath_; }

 private:
  SourceLocation where_;
  std::string keyPath_;
};

// A failure while running (numerical blow-up, an unwanted fall, an I/O error).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace athletics
