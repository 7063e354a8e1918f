#pragma once
// EnergyBudget: the fluid's mechanical energy in the tank frame and what each part of a step did
// to it (issue 12), so that one run says where a wave's damping comes from.
//
//   E = sum_i m (|u_i|^2 / 2 - g_t . x_i),  m = rho l0^3, g_t = R^T g (gravity in tank axes)
//
// Each part of the step (ARCHITECTURE.md, "The step") moves u and x; its term is E after it less
// E before it, summed over the fluid particles:
//   body_force   predict, u* = u^n + dt f (eq. 2): the work of the inertial forces of a moving
//                tank, and the time discretisation's error of gravity's work (0 in the limit)
//   viscosity    dt nu lap u (eq. 2, eq. 6)
//   collisions   the collision model
//   pressure     the correction u^{n+1} = u* - dt grad P / rho (eq. 5): for an incompressible
//                fluid with P = 0 at the surface and walls at rest the pressure does no work,
//                so in a tank at rest this term is the projection's numerical dissipation
//   wall_clamps  fluid put back inside the tank with its outward velocity removed
// and pressure_clamp is the part of `pressure` that the clamp of negative pressure made (the
// correction's energy change with the clamped pressure less that with the unclamped one, both
// from u*: a first-order estimate, since the unclamped run would diverge from the clamped one).
// With the tank at rest the terms add up to E's change exactly; a rotating tank turns g_t
// between steps, which changes the potential energy outside the terms.
#include <array>
#include <cstddef>
#include <string>

namespace mps {

enum class EnergyTerm { BodyForce, Viscosity, Collisions, Pressure, Shifting, WallClamps, Count };
constexpr std::size_t kEnergyTermCount = static_cast<std::size_t>(EnergyTerm::Count);

/// The term's name in energy.csv and summary.json ("body_force", ...).
const char *energyTermName(EnergyTerm term);

struct EnergyBudget {
  double kinetic = 0.0;   ///< J, sum m |u|^2 / 2 at the end of the step
  double potential = 0.0; ///< J, sum -m g_t . x at the end of the step
  std::array<double, kEnergyTermCount> change{}; ///< J, E's change by each part of the step
  double pressure_clamp = 0.0;                   ///< J, the clamp's share of change[Pressure]

  double total() const { return kinetic + potential; }
  double &operator[](EnergyTerm term) { return change[static_cast<std::size_t>(term)]; }
  double operator[](EnergyTerm term) const { return change[static_cast<std::size_t>(term)]; }
  /// Adds `step`'s changes and takes its kinetic and potential energy (a running budget).
  void accumulate(const EnergyBudget &step);
};

} // namespace mps
