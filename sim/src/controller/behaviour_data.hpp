// Reading a behaviour's data file, assets/behaviours/BEHAVIOUR.yaml (gains, constants, poses).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "athletics/errors.hpp"

namespace athletics::sim {

// The parsed file; InputError with the file (and line) if it is missing or malformed.
inline YAML::Node loadBehaviourData(const std::string& path, const std::string& behaviour) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError({path, 0, 0}, "", "cannot read the " + behaviour + " behaviour's data file");
  } catch (const YAML::Exception& error) {
    throw InputError({path, error.mark.line + 1, error.mark.column + 1}, "", error.msg);
  }
}

}  // namespace athletics::sim
