#pragma once
// A level whose hot loop is compiled per restitution law (particles, DSMC) can run only the laws of
// its list. It refuses any other when the scene is checked (`vgas check`, and before a run starts),
// naming the key, instead of failing inside the run.
#include <string>

#include <fmt/core.h>

#include "core/scene/scene.hpp"
#include "core/scene/scene_error.hpp"

namespace vgas {

template <class Laws>
void refuse_uncompiled_laws(const Scene& scene, const std::string& level) {
  auto check = [&](const RestitutionLaw& law, const std::string& key) {
    if (Laws::contains(law)) return;
    throw_scene_error(scene, key,
                      fmt::format("\"{}\" cannot be used by the {} level: its hot loop is compiled only for the laws "
                                  "registered in core/model/restitution_laws.hpp; allowed: {}",
                                  law.key(), level, Laws::keys_text()));
  };
  check(scene.restitution, "restitution.law");
  if (scene.wall_restitution) check(*scene.wall_restitution, "wall_restitution.law");
}

}  // namespace vgas
