#include "compare/accuracy_knobs.hpp"

#include <fmt/format.h>
#include <set>
#include <sstream>

#include "core/scene/errors.hpp"

namespace vgas::compare {

std::vector<Knob> accuracy_knobs(const std::string& level, const Scene& s, const LevelRegistry& levels) {
  const LevelDescriptor* l = find_level(level, levels);
  if (l && l->accuracy_knobs) return l->accuracy_knobs(s);
  throw InputError("--levels", "levels", fmt::format("\"{}\" has no accuracy knobs; allowed: {}", level, level_names_text(levels)));
}

std::string held_text(const Knob& knob, const char* separator) {
  std::string out;
  for (auto& h : knob.held) out += (out.empty() ? "" : separator) + h;
  return out;
}

std::string knob_title(const Knob& knob) {
  return knob.held.empty() ? knob.key : fmt::format("{} ({} held)", knob.key, held_text(knob, ", "));
}

std::vector<std::string> parse_accuracy_observables(const std::string& text) {
  static const std::set<std::string> allowed{"P", "N_c", "dI", "T_total", "T_bed", "piston_force", "profile"};
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    if (!allowed.count(item))
      throw InputError("--observables", "observables",
                       fmt::format("\"{}\" is not an observable; allowed: P, N_c, dI, T_total, T_bed, piston_force, profile", item));
    out.push_back(item);
  }
  if (out.empty())
    throw InputError("--observables", "observables", "empty; allowed: a comma-separated list of P, N_c, dI, T_total, T_bed, piston_force, profile");
  return out;
}

}  // namespace vgas::compare
