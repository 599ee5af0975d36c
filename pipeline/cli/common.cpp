#include <cstdlib>

#include "commands.hpp"

namespace athletics::cli {

std::string defaultProjectRoot() {
  const char* fromEnvironment = std::getenv("ATHLETICS_ROOT");
  return fromEnvironment && *fromEnvironment ? fromEnvironment : ATHLETICS_SOURCE_DIR;
}

}  // namespace athletics::cli
