#include "arguments.hpp"

#include <algorithm>
#include <cstdio>

#include "athletics/errors.hpp"

namespace athletics::cli {

Arguments::Arguments(const std::vector<std::string>& args, const CommandSpec& spec) : spec_(spec) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(spec.usage, stdout);
      help_ = true;
      return;
    }
    std::string inlineValue;
    bool hasInlineValue = false;
    if (const std::size_t equals = arg.find('='); arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      inlineValue = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
      hasInlineValue = true;
    }
    if (const std::vector<std::string>* names = spellings(arg)) {
      if (!hasInlineValue && i + 1 == args.size()) fail(arg + " needs a value");
      values_[names->front()] = hasInlineValue ? inlineValue : args[++i];
    } else if (!hasInlineValue && std::find(spec.flags.begin(), spec.flags.end(), arg) != spec.flags.end()) {
      flags_.insert(arg);
    } else if (!arg.empty() && arg[0] == '-') {
      fail("unknown option '" + args[i] + "'");
    } else if (positional_.empty()) {
      positional_ = arg;
    } else {
      fail("one shot at a time (got '" + positional_ + "' and '" + arg + "')");
    }
  }
  if (positional_.empty()) fail("no shot given");
}

const std::vector<std::string>* Arguments::spellings(const std::string& option) const {
  for (const std::vector<std::string>& names : spec_.options)
    if (std::find(names.begin(), names.end(), option) != names.end()) return &names;
  return nullptr;
}

std::string Arguments::value(const std::string& option, const std::string& fallback) const {
  const std::vector<std::string>* names = spellings(option);
  const auto found = names ? values_.find(names->front()) : values_.end();
  return found == values_.end() ? fallback : found->second;
}

bool Arguments::has(const std::string& option) const {
  const std::vector<std::string>* names = spellings(option);
  return flags_.count(option) > 0 || (names && values_.count(names->front()) > 0);
}

void Arguments::fail(const std::string& what) const {
  throw InputError({"athletics " + spec_.command, 0, 0}, "", what + "\n\n" + spec_.usage);
}

std::string Arguments::required(const std::string& option, const std::string& example) const {
  if (!has(option)) fail("no " + option + " given (" + example + ")");
  return value(option);
}

bool parseWholeNumber(const std::string& text, int min, int max, int& value) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = std::stoi(text);
  return value >= min && value <= max;
}

}  // namespace athletics::cli
