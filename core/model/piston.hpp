#pragma once
// Piston waveforms (docs/physics.md §1): one file per waveform (core/model/piston_<name>.hpp), each carrying
// its scene key, position, velocity, acceleration, maximum speed and acceleration, the times where
// its acceleration jumps (`next_switch`) and its phase convention (`lowest_phase`: the fraction of a
// period after t = 0 at which the piston is lowest, phase 0 of every measurement). This is the one
// registration place: the variant below lists them, scene_io accepts their keys.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/model/piston_parabolic.hpp"
#include "core/model/piston_sine.hpp"

namespace vgas {

using PistonMotion = std::variant<ParabolicPiston, SinePiston>;

inline double piston_position(const PistonMotion& p, double t) {
  return std::visit([t](const auto& w) { return w.position(t); }, p);
}
inline double piston_velocity(const PistonMotion& p, double t) {
  return std::visit([t](const auto& w) { return w.velocity(t); }, p);
}
inline double piston_acceleration(const PistonMotion& p, double t) {
  return std::visit([t](const auto& w) { return w.acceleration(t); }, p);
}
inline double piston_max_speed(const PistonMotion& p) {
  return std::visit([](const auto& w) { return w.max_speed(); }, p);
}
inline double piston_max_acceleration(const PistonMotion& p) {
  return std::visit([](const auto& w) { return w.max_acceleration(); }, p);
}
inline double piston_period(const PistonMotion& p) {
  return std::visit([](const auto& w) { return w.period(); }, p);
}
// The first time strictly after t at which the acceleration jumps (infinity for a smooth waveform).
inline double piston_next_switch(const PistonMotion& p, double t) {
  return std::visit([t](const auto& w) { return w.next_switch(t); }, p);
}
// The phase convention, written once per waveform: phase 0 = piston lowest, at this fraction of a
// period after t = 0, and at this time in the first period.
inline double piston_lowest_phase(const PistonMotion& p) {
  return std::visit([](const auto& w) { return w.lowest_phase; }, p);
}
inline double piston_lowest_time(const PistonMotion& p) {
  return std::visit([](const auto& w) { return w.lowest_phase * w.period(); }, p);
}
// The waveform's scene key (a view of the type's static key: it outlives any Scene).
inline std::string_view waveform_key(const PistonMotion& p) {
  return std::visit([](const auto& w) { return std::string_view(w.key); }, p);
}

// The waveforms a scene may name, and the one a key names (stroke A, frequency f).
inline std::vector<std::string> waveform_keys() {
  std::vector<std::string> out;
  [&]<class... W>(std::variant<W...>*) { (out.push_back(W::key), ...); }(static_cast<PistonMotion*>(nullptr));
  return out;
}
inline PistonMotion make_piston(std::string_view key, double stroke, double frequency) {
  PistonMotion out = ParabolicPiston{stroke, frequency};
  [&]<class... W>(std::variant<W...>*) {
    ((key == W::key ? void(out = W{stroke, frequency}) : void()), ...);
  }(static_cast<PistonMotion*>(nullptr));
  return out;
}

}  // namespace vgas
