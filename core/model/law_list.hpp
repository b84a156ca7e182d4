#pragma once
// A compile-time list of restitution laws: what the hot loops are instantiated for, and (through
// LawCatalog) what a scene may name. The built-in list is core/model/restitution_laws.hpp; a test may
// extend it with `BuiltinLaws::with<MyLaw>`.
#include <functional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/model/restitution_law.hpp"

namespace vgas {

// A law's scene section as data: its key and parameters (read and range-checked by scene_io) and
// how to build it from the values, in the order of the parameters.
struct LawEntry {
  struct Parameter {
    std::string key;
    double fallback;
    NumberRange range;
  };
  std::string key;
  std::vector<Parameter> parameters;
  std::function<RestitutionLaw(const std::vector<double>&)> make;

  bool has(const std::string& parameter) const {
    for (const auto& p : parameters)
      if (p.key == parameter) return true;
    return false;
  }
};

// The laws a scene may name, in the order of the list (scene_io's allowed values).
struct LawCatalog {
  std::vector<LawEntry> laws;
  std::string fallback;  // the law of a [restitution] section without `law`
  const LawEntry* find(const std::string& key) const {
    for (const auto& l : laws)
      if (l.key == key) return &l;
    return nullptr;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& l : laws) out.push_back(l.key);
    return out;
  }
};

template <RestitutionLawType L>
LawEntry law_entry() {
  LawEntry e;
  e.key = L::key;
  for (const auto& p : L::parameters()) e.parameters.push_back({p.key, p.fallback, p.range});
  e.make = [](const std::vector<double>& values) {
    L law;
    std::size_t k = 0;
    for (const auto& p : L::parameters()) law.*p.field = values.at(k++);
    return RestitutionLaw(law);
  };
  return e;
}

template <RestitutionLawType... Laws>
struct LawList {
  using variant = std::variant<Laws...>;
  template <class Other>
  using with = LawList<Laws..., Other>;

  static bool contains(const RestitutionLaw& law) { return (... || (law.get_if<Laws>() != nullptr)); }
  static std::string keys_text() {
    std::string out;
    ((out += (out.empty() ? "" : ", ") + std::string(Laws::key)), ...);
    return out;
  }
  // The concrete law, for std::visit into code instantiated per law. Callers check `contains` first
  // (levels refuse an unlisted law when the scene is checked, core/law_support.hpp).
  static variant to_variant(const RestitutionLaw& law) {
    std::optional<variant> out;
    ((out ? void() : (law.get_if<Laws>() ? void(out.emplace(*law.get_if<Laws>())) : void())), ...);
    if (!out) throw std::logic_error("restitution law \"" + std::string(law.key()) + "\" is not compiled in; allowed: " + keys_text());
    return *out;
  }
  static LawCatalog catalog(std::string fallback) { return {{law_entry<Laws>()...}, std::move(fallback)}; }
};

// r(v) of a law held as the compiled variant: one visit, the law's operator() inlined.
template <class... Laws>
double restitution(const std::variant<Laws...>& law, double impact_speed) {
  return std::visit([impact_speed](const auto& l) { return l(impact_speed); }, law);
}

}  // namespace vgas
