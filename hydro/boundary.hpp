#pragma once
// What the steady model asks of a wall (Cantera's Domain1D habit: a boundary is an object that owns
// its rows), and `Boundary`, one of the registered wall types behind the operations: each operation
// is one visit here, so HydroModel never asks which wall it has.
#include <concepts>
#include <optional>
#include <utility>
#include <variant>

namespace vgas::hydro {

// The energy a wall exchanges with the gas per unit width (W/m): the work it does on the gas and the
// inelastic loss at it. Split for the power budget (injected vs dissipated channels).
struct WallPower {
  double work = 0, loss = 0;
};

// A wall of the steady model, seen from the gas at its edge node (density n, temperature T):
//   power_into_gas(n, T)  the energy flux into the gas at the wall's face: the boundary term of the
//                         edge's energy row (docs/physics.md §4.5);
//   power_split(n, T)     the same as work and loss, for the budget;
//   fixed_temperature()   a temperature when the wall imposes it: the wall then owns the edge's
//                         energy row (T = T_w, algebraic in the pseudo-transient DAE) and its face
//                         flux is whatever closes the edge cell's balance.
template <class W>
concept SteadyWall = requires(const W& w, double n, double T) {
  { w.power_into_gas(n, T) } -> std::same_as<double>;
  { w.power_split(n, T) } -> std::same_as<WallPower>;
  { w.fixed_temperature() } -> std::same_as<std::optional<double>>;
};

// A wall that can close the box from above also gives the lid observable: the mean impulse per
// collision Delta I of a gas at T (disk mass m) on it (docs/physics.md §4.5).
template <class W>
concept SteadyLid = SteadyWall<W> && requires(const W& w, double T, double m) {
  { w.mean_impulse(T, m) } -> std::same_as<double>;
};

template <SteadyWall... W>
class Boundary {
 public:
  template <class X>
    requires(std::same_as<std::decay_t<X>, W> || ...)
  Boundary(X&& wall) : wall_(std::forward<X>(wall)) {}  // NOLINT: implicit, as a variant's

  double power_into_gas(double n, double T) const {
    return std::visit([&](const auto& w) { return w.power_into_gas(n, T); }, wall_);
  }
  WallPower power_split(double n, double T) const {
    return std::visit([&](const auto& w) { return w.power_split(n, T); }, wall_);
  }
  std::optional<double> fixed_temperature() const {
    return std::visit([](const auto& w) { return w.fixed_temperature(); }, wall_);
  }
  double mean_impulse(double T, double m) const
    requires(SteadyLid<W> && ...)
  {
    return std::visit([&](const auto& w) { return w.mean_impulse(T, m); }, wall_);
  }

  const std::variant<W...>& variant() const { return wall_; }

 private:
  std::variant<W...> wall_;
};

}  // namespace vgas::hydro
