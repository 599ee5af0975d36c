// The command-line rules the stage subcommands share: one positional argument (the shot), options
// that take a value (`--sim FILE` or `--sim=FILE`), flags, and --help. A mistake is bad input:
// "athletics COMMAND: what is wrong", then the command's usage, exit code 2.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace athletics::cli {

struct CommandSpec {
  std::string command;                             // e.g. "sim"
  const char* usage = "";
  std::vector<std::vector<std::string>> options;   // each: the spellings of one valued option, e.g. {"-o", "--output"}
  std::vector<std::string> flags;                  // e.g. "--force"
};

class Arguments {
 public:
  // Throws InputError for an unknown option, a missing value, or other than one positional.
  Arguments(const std::vector<std::string>& args, const CommandSpec& spec);

  bool help() const { return help_; }              // --help or -h was given (usage printed)
  const std::string& shot() const { return positional_; }
  // The value of an option (by any of its spellings), or `fallback` if it was not given.
  std::string value(const std::string& option, const std::string& fallback = "") const;
  bool has(const std::string& option) const;       // a flag, or a valued option that was given
  // "athletics COMMAND: what" + usage, as an InputError.
  [[noreturn]] void fail(const std::string& what) const;
  // Throws unless the option was given.
  std::string required(const std::string& option, const std::string& example) const;

 private:
  const std::vector<std::string>* spellings(const std::string& option) const;
  const CommandSpec& spec_;
  bool help_ = false;
  std::string positional_;
  std::map<std::string, std::string> values_;      // by the option's first spelling
  std::set<std::string> flags_;
};

// Whole numbers for option values: "24" → 24; false for anything else or beyond [min, max].
bool parseWholeNumber(const std::string& text, int min, int max, int& value);

}  // namespace athletics::cli
