#pragma once
// What a restitution law is (docs/physics.md §2) and the value that holds any one of them.
//
// A law is a small value type in its own file (core/model/restitution_<name>.hpp) that carries what every
// level needs from it: r(v); the impact speeds where r is not smooth (`kinks`, where quadratures
// split); closed forms of the Maxwellian averages of docs/physics.md §4 where they exist (hydro falls
// back to GSL quadrature otherwise); its scene key and parameters; a one-line description.
// The laws the levels compile for are listed once, in core/model/restitution_laws.hpp.
//
// `RestitutionLaw` holds one law for the cold paths (scene I/O, hydro's quadratures) behind a small
// interface; the hot loops (particles, DSMC) never call through it: they get the concrete type from
// the compiled list (LawList::to_variant) and are instantiated per law.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vgas {

// The allowed range of one number read from a scene, with the text the error message shows.
struct NumberRange {
  double lo, hi;
  bool lo_open, hi_open;
  const char* text;
};

// One parameter of a law's scene section: its key, default and range, and the field it sets.
template <class Law>
struct LawParameter {
  const char* key;
  double Law::*field;
  double fallback;
  NumberRange range;
};

// The interface a law type provides. Optional members, detected where used:
//   double rayleigh_inelasticity(double s) const;     eps = 1 - e_eff^2 for Rayleigh speeds of scale s
//   double rayleigh_pressure_factor(double s) const;  1 + e_p (same)
//   static constexpr bool constant = true;            r does not depend on v
template <class L>
concept RestitutionLawType = requires(const L& law, double v) {
  { L::key } -> std::convertible_to<std::string_view>;
  { law(v) } -> std::convertible_to<double>;
  { law.kinks() } -> std::convertible_to<std::vector<double>>;
  { law.describe() } -> std::convertible_to<std::string>;
  L::parameters();
};

class RestitutionLaw {
 public:
  template <RestitutionLawType L>
  RestitutionLaw(L law) : model_(std::make_shared<const Model<L>>(std::move(law))) {}

  // Cold paths only (one virtual call): the hot loops use the concrete type.
  double operator()(double impact_speed) const { return model_->r(impact_speed); }
  std::string_view key() const { return model_->key(); }
  std::vector<double> kinks() const { return model_->kinks(); }  // m/s, where r(v) is not smooth
  bool constant() const { return model_->constant(); }
  // Closed forms of the Maxwellian averages (docs/physics.md §4), or nothing: then quadrature.
  std::optional<double> rayleigh_inelasticity(double speed) const { return model_->inelasticity(speed); }
  std::optional<double> rayleigh_pressure_factor(double speed) const { return model_->pressure_factor(speed); }
  std::string describe() const { return model_->describe(); }
  std::vector<std::pair<std::string, double>> parameters() const { return model_->parameters(); }

  // The concrete law, if it is an L (how a level picks its instantiation).
  template <class L>
  const L* get_if() const {
    const auto* m = dynamic_cast<const Model<L>*>(model_.get());
    return m ? &m->law : nullptr;
  }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual double r(double v) const = 0;
    virtual std::string_view key() const = 0;
    virtual std::vector<double> kinks() const = 0;
    virtual bool constant() const = 0;
    virtual std::optional<double> inelasticity(double s) const = 0;
    virtual std::optional<double> pressure_factor(double s) const = 0;
    virtual std::string describe() const = 0;
    virtual std::vector<std::pair<std::string, double>> parameters() const = 0;
  };
  template <class L>
  struct Model final : Concept {
    explicit Model(L l) : law(std::move(l)) {}
    L law;
    double r(double v) const override { return law(v); }
    std::string_view key() const override { return L::key; }
    std::vector<double> kinks() const override { return law.kinks(); }
    bool constant() const override {
      if constexpr (requires { L::constant; }) return L::constant;
      else return false;
    }
    std::optional<double> inelasticity(double s) const override {
      if constexpr (requires { law.rayleigh_inelasticity(s); }) return law.rayleigh_inelasticity(s);
      else return std::nullopt;
    }
    std::optional<double> pressure_factor(double s) const override {
      if constexpr (requires { law.rayleigh_pressure_factor(s); }) return law.rayleigh_pressure_factor(s);
      else return std::nullopt;
    }
    std::string describe() const override { return law.describe(); }
    std::vector<std::pair<std::string, double>> parameters() const override {
      std::vector<std::pair<std::string, double>> out;
      for (const auto& p : L::parameters()) out.emplace_back(p.key, law.*p.field);
      return out;
    }
  };
  std::shared_ptr<const Concept> model_;
};

}  // namespace vgas
