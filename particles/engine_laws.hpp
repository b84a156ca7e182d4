#pragma once
// The engines of one flight policy, spin choice and neighbour structure, for every TC choice and
// every pair (disk law, wall law) of a law list: the laws are compile-time types, so r(v) is inlined
// in the hot loop and a constant law never evaluates a power. Included by engine_<flight>_<spin>*.cpp
// (BuiltinLaws) and by a test that runs a law of its own.
#include <type_traits>
#include <variant>

#include "core/restitution_laws.hpp"
#include "particles/engine.hpp"
#include "particles/engine_entry.hpp"

namespace vgas::particles {

template <class Flight, bool Rough, bool Lists, class Laws>
Result run_engines_for(const Scene& scene, const RunControl& control, Progress& progress) {
  using Switch = std::variant<std::false_type, std::true_type>;
  const Switch tc = scene.tc ? Switch(std::true_type{}) : Switch(std::false_type{});
  return std::visit(
      [&](auto t, auto disk_law, auto wall_law) {
        using E = Effects<Flight, Rough, decltype(t)::value, decltype(disk_law), decltype(wall_law), Lists>;
        return Engine<E>(scene, control, progress).run();
      },
      tc, Laws::to_variant(scene.restitution), Laws::to_variant(scene.wall_law()));
}

template <class Flight, bool Rough, bool Lists>
Result run_engines(const Scene& scene, const RunControl& control, Progress& progress) {
  return run_engines_for<Flight, Rough, Lists, BuiltinLaws>(scene, control, progress);
}

}  // namespace vgas::particles
