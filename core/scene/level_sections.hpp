#pragma once
// The levels' own scene sections ([dsmc], [hydro], [particles], ...) as a Scene holds them: core/
// knows neither their types nor their keys. Each value is stored under its section's name by the
// level's reader (core/scene/scene_section.hpp) and read back through the level's typed accessor (e.g.
// dsmc::settings(scene), dsmc/settings.hpp).
#include <any>
#include <map>
#include <stdexcept>
#include <string>

namespace vgas {

class LevelSections {
 public:
  // The section's value, or the defaults of T when the scene has none (a Scene built in code, or
  // read without that level's reader).
  template <class T>
  const T& value_or_default(const std::string& name) const {
    static const T defaults{};
    const auto it = values_.find(name);
    return it == values_.end() ? defaults : checked<T>(it->second, name);
  }
  // The section's value to be changed; the defaults of T are stored first when absent.
  template <class T>
  T& value(const std::string& name) {
    auto it = values_.find(name);
    if (it == values_.end()) it = values_.emplace(name, T{}).first;
    return checked<T>(it->second, name);
  }
  void set(const std::string& name, std::any value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) > 0; }

 private:
  // Two levels registering one section name with different types is a programming error.
  template <class T, class Any>
  static auto& checked(Any& value, const std::string& name) {
    auto* p = std::any_cast<T>(&value);
    if (!p) throw std::logic_error("scene section [" + name + "] holds another type than its accessor asks for");
    return *p;
  }
  std::map<std::string, std::any> values_;
};

}  // namespace vgas
