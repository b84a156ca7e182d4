#include <type_traits>
#include <variant>

#include "particles/engine_entry.hpp"
#include "particles/flight_policy.hpp"
#include "particles/neighbour_choice.hpp"

namespace vgas::particles {

Result run_selected_engine(const Scene& scene, const RunControl& control, Progress& progress) {
  using Flight = std::variant<StraightFlight, GravityFlight>;
  using Switch = std::variant<std::false_type, std::true_type>;
  // A [gravity] section with g = 0 is a straight flight too: nothing to pay for.
  const Flight flight = scene.gravity_g() > 0 ? Flight(GravityFlight{scene.gravity_g()}) : Flight(StraightFlight{});
  const Switch rough = scene.rotation ? Switch(std::true_type{}) : Switch(std::false_type{});
  const bool wants_lists = use_neighbour_lists(scene);  // refuses "lists" in a build without them
#if VGAS_NEIGHBOUR_LISTS
  const Switch lists = wants_lists ? Switch(std::true_type{}) : Switch(std::false_type{});
#else
  // Without VGAS_NEIGHBOUR_LISTS the list engines are not compiled: the dispatch names only the cells.
  (void)wants_lists;
  const std::variant<std::false_type> lists;
#endif
  // TC and the restitution laws are chosen inside (particles/engine_laws.hpp).
  return std::visit(
      [&](auto f, auto r, auto l) {
        return run_engines<decltype(f), decltype(r)::value, decltype(l)::value>(scene, control, progress);
      },
      flight, rough, lists);
}

}  // namespace vgas::particles
