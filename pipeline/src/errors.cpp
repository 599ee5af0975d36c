#include "athletics/errors.hpp"

namespace athletics {
namespace {
std::string formatInputError(const SourceLocation& where, const std::string& keyPath,
                             const std::string& what) {
  std::string text = where.file;
  if (where.line > 0) text += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  text += ": ";
  if (!keyPath.empty()) text += keyPath + ": ";
  return text + what;
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& keyPath,
                       const std::string& what)
    : std::runtime_error(formatInputError(where, keyPath, what)), where_(where), keyPath_(keyPath) {}

}  // namespace athletics
