#include "hydro/initial_guess.hpp"

#include "hydro/adaptive_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vgas::hydro {

std::optional<double> dilute_balance_temperature(const HydroModel& model) {
  const auto& gas = model.gas();
  const auto& geo = model.geometry();
  const double m = gas.mass();
  const double nbar = geo.mass_per_width / (geo.z_lid - geo.z_bottom);
  auto budget = [&](double x) {  // x = ln(T/m)
    const double T = m * std::exp(x);
    const double in = model.bottom().power_into_gas(nbar, T);
    double out = gas.transport(nbar, T).zeta * T * geo.mass_per_width;
    out += -model.top().power_into_gas(nbar, T);  // the lid's loss
    return in - out;
  };
  double lo = EffectiveRestitution::log_lo, hi = EffectiveRestitution::log_hi;
  if (budget(hi) > 0 || budget(lo) < 0) return std::nullopt;
  for (int k = 0; k < 100 && hi - lo > 1e-10; ++k) {
    const double mid = 0.5 * (lo + hi);
    (budget(mid) > 0 ? lo : hi) = mid;
  }
  return m * std::exp(0.5 * (lo + hi));
}

std::vector<double> isothermal_state(const HydroModel& model, double T) {
  std::vector<double> Ts(model.nodes(), T);
  return model.state_from(Ts, model.lid_pressure_for(Ts));
}

std::optional<std::vector<double>> previous_temperatures(const HydroModel& model, const Result& previous) {
  const auto& s = model.grid().s;
  if (!previous.profiles.empty()) {
    const auto& p = previous.profiles.front();
    auto n = p.field.find("n"), T = p.field.find("T");
    if (n != p.field.end() && T != p.field.end() && p.z.size() >= 2) {
      // Each occupied bin's mass centre in the normalised mass coordinate, and its temperature;
      // linear interpolation between them (the bins hold mass exactly, result_builder.cpp).
      const std::size_t B = p.z.size();
      std::vector<double> centre, temp;
      double total = 0;
      for (std::size_t b = 0; b < B; ++b) total += std::max(0.0, n->second[b]);
      double below = 0;
      for (std::size_t b = 0; b < B && total > 0; ++b) {
        const double mass = std::max(0.0, n->second[b]);
        if (mass > 0 && T->second[b] > 0 && std::isfinite(T->second[b])) {
          centre.push_back((below + 0.5 * mass) / total);
          temp.push_back(T->second[b]);
        }
        below += mass;
      }
      if (centre.size() >= 2) return interpolate_on(centre, temp, s);
    }
  }
  const double Tbed = previous.get("T_bed").value;
  if (std::isfinite(Tbed) && Tbed > 0) return std::vector<double>(s.size(), Tbed);
  return std::nullopt;
}

}  // namespace vgas::hydro
