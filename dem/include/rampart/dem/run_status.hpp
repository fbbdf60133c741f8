// How a run of steps ended (the status), kept apart from what it produced
// (the world's state and the stage's summary): the caller decides what a
// step limit or a blow-up means for its scene.
#pragma once

#include <string>

namespace rampart::dem {

enum class Termination {
  kCompleted,         // ran the steps it was asked for
  kAllAsleep,         // every dynamic body went to Box2D sleep
  kKineticEnergyLow,  // the kinetic-energy rest criterion held
  kHeightSteady,      // the mean-height rest criterion held
  kStepLimit,         // stopped at the step limit before coming to rest
  kBlowUp,            // non-finite or runaway state (message says which body)
  kInvalidInput,      // rejected before stepping (message names the field)
};

const char* termination_name(Termination kind);

struct RunStatus {
  Termination kind = Termination::kCompleted;
  std::string message;  // empty unless something needs saying
  long steps = 0;       // steps taken by this run

  // Blow-up and invalid input are failures; a step limit is an outcome.
  bool failed() const {
    return kind == Termination::kBlowUp || kind == Termination::kInvalidInput;
  }
};

}  // namespace rampart::dem
