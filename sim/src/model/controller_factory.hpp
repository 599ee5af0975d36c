// Creates the controller of an actor's behaviour (stand, and the behaviours that follow).
#pragma once

#include <memory>
#include <string>

#include "model/human_system.hpp"

namespace athletics::sim {

std::unique_ptr<ActorController> makeController(const ActorModel& actor, const SimTK::SimbodyMatterSubsystem& matter,
                                                const std::string& projectRoot);

// The data files a behaviour's controller reads (inputs of the sim stage's hash).
std::vector<std::string> behaviourDataFiles(const std::string& behaviour, const std::string& projectRoot);

}  // namespace athletics::sim
