#pragma once
// The closed list of compiled-in physics engines.
#include <functional>
#include <memory>
#include <string>

#include "core/registry.h"
#include "sim/engine.h"

namespace ft::sim {

using EngineFactory = std::function<std::unique_ptr<Engine>()>;

// All engines compiled into this build, sorted by name.
const Registry<EngineFactory>& Engines();

// A new engine by registry name; throws ft::InputError listing the valid names.
std::unique_ptr<Engine> MakeEngine(const std::string& name);

}  // namespace ft::sim
