#include "rampart/dem/run_status.hpp"

namespace rampart::dem {

const char* termination_name(Termination kind) {
  switch (kind) {
    case Termination::kCompleted:
      return "completed";
    case Termination::kAllAsleep:
      return "all-asleep";
    case Termination::kKineticEnergyLow:
      return "kinetic-energy-low";
    case Termination::kHeightSteady:
      return "height-steady";
    case Termination::kStepLimit:
      return "step-limit";
    case Termination::kBlowUp:
      return "blow-up";
    case Termination::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

}  // namespace rampart::dem
