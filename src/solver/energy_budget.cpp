#include "solver/energy_budget.hpp"

namespace mps {

const char *energyTermName(EnergyTerm term) {
  switch (term) {
  case EnergyTerm::BodyForce: return "body_force";
  case EnergyTerm::Viscosity: return "viscosity";
  case EnergyTerm::Collisions: return "collisions";
  case EnergyTerm::Pressure: return "pressure";
  case EnergyTerm::Shifting: return "shifting";
  case EnergyTerm::WallClamps: return "wall_clamps";
  case EnergyTerm::Count: break;
  }
  return "?";
}

void EnergyBudget::accumulate(const EnergyBudget &step) {
  kinetic = step.kinetic;
  potential = step.potential;
  for (std::size_t t = 0; t < kEnergyTermCount; ++t) change[t] += step.change[t];
  pressure_clamp += step.pressure_clamp;
}

} // namespace mps
