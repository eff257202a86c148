#include "core/sim/motion.hpp"

namespace sins::sim {
std::unique_ptr<Motion> makeFigureEightMotion(const ScenarioConfig&) {
  return nullptr;  // next commit
}
}  // namespace sins::sim
