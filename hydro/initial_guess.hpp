#pragma once
// Initial states for Newton (docs/physics.md §5): the dilute isothermal guess, whose temperature closes
// the global energy budget <Pi>(nbar, T) = D(nbar, T) + zeta(nbar, T) T M_total at the mean density,
// with the exact isothermal (barometric) profile for that T; or the profile of a previous Result
// (continuation in a scan), mapped onto this grid in the normalised mass coordinate.
#include <optional>
#include <vector>

#include "core/run/result.hpp"
#include "hydro/hydro_model.hpp"

namespace vgas::hydro {

// The energy-balance temperature of the uniform gas (J). nullopt when nothing dissipates energy
// (then no steady state exists).
std::optional<double> dilute_balance_temperature(const HydroModel& model);

std::vector<double> isothermal_state(const HydroModel& model, double T);
// The temperature profile of a previous hydro Result (its profile "n", "T" as a function of the
// normalised mass), or its T_bed when it has no profile; nullopt when it carries neither.
std::optional<std::vector<double>> previous_temperatures(const HydroModel& model, const Result& previous);

}  // namespace vgas::hydro
