#pragma once
// The engines of one flight policy, spin choice and neighbour structure, for every TC choice and
// every disk law of a law list: the disk law is a compile-time type, so r(v) is inlined in the pair
// collision and a constant law never evaluates a power; the wall law is any law of the same list,
// visited at each wall contact (particles/engine.hpp, Effects). Included by
// engine_<flight>_<spin>*.cpp (BuiltinLaws) and by a test that runs a law of its own.
#include <type_traits>
#include <variant>

#include "core/model/restitution_laws.hpp"
#include "particles/engine.hpp"
#include "particles/engine_entry.hpp"

namespace vgas::particles {

template <class Flight, bool Rough, bool Lists, class Laws>
Result run_engines_for(const Scene& scene, const RunControl& control, Progress& progress) {
  using Switch = std::variant<std::false_type, std::true_type>;
  const Switch tc = scene.tc ? Switch(std::true_type{}) : Switch(std::false_type{});
  return std::visit(
      [&](auto t, auto disk_law) {
        using E = Effects<Flight, Rough, decltype(t)::value, decltype(disk_law), Laws, Lists>;
        return Engine<E>(scene, control, progress).run();
      },
      tc, Laws::to_variant(scene.restitution));
}

template <class Flight, bool Rough, bool Lists>
Result run_engines(const Scene& scene, const RunControl& control, Progress& progress) {
  return run_engines_for<Flight, Rough, Lists, BuiltinLaws>(scene, control, progress);
}

}  // namespace vgas::particles
