#include "core/io/h5md_trajectory.hpp"

#include <pwd.h>
#include <unistd.h>

#include <tuple>

#include "core/io/hdf5_util.hpp"
#include "core/scene/errors.hpp"

namespace vgas {
namespace {

void write_metadata(hid_t file, const std::string& author) {
  auto h5md = h5::create_group(file, "h5md");
  h5::write_int_attr(h5md.id(), "version", {1, 1}, false);
  auto a = h5::create_group(h5md.id(), "author");
  h5::write_attr(a.id(), "name", author);
  auto c = h5::create_group(h5md.id(), "creator");
  h5::write_attr(c.id(), "name", std::string("vgas"));
  h5::write_attr(c.id(), "version", std::string(VGAS_VERSION));
  // The units module: every dimensionful dataset carries its SI unit.
  auto units = h5::create_group(h5md.id(), "modules/units");
  h5::write_int_attr(units.id(), "version", {1, 0}, false);
  h5::write_vlen_string_attr(units.id(), "system", "SI");
}

void write_unit(hid_t group, const std::string& dataset, const std::string& unit) {
  h5::Object d(H5Dopen2(group, dataset.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + dataset);
  h5::write_vlen_string_attr(d.id(), "unit", unit);
}

// One particle group (all frames of one kind) and its observables.
void write_frames(hid_t file, const std::string& name, const std::vector<Snapshot>& frames, const Scene& scene) {
  const std::size_t N = frames.front().x.size();
  std::vector<double> xz;
  std::vector<double> time, piston_z, phase;
  std::vector<long long> step;
  xz.reserve(frames.size() * N * 2);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Snapshot& f = frames[k];
    if (f.x.size() != N || f.z.size() != N)
      throw RuntimeFailure("H5MD: the " + name + " hold different disk counts (" + std::to_string(N) + " and " +
                           std::to_string(f.x.size()) + "); one particle group needs one count");
    for (std::size_t i = 0; i < N; ++i) xz.push_back(f.x[i]), xz.push_back(f.z[i]);
    step.push_back(static_cast<long long>(k));
    time.push_back(f.time);
    piston_z.push_back(f.piston_z);
    phase.push_back(f.phase);
  }
  auto g = h5::create_group(file, "particles/" + name);
  {
    auto box = h5::create_group(g.id(), "box");
    h5::write_int_attr(box.id(), "dimension", {2}, true);
    h5::write_string_array_attr(box.id(), "boundary", {"periodic", "none"});
    // z is bounded by the walls, not periodic: its edge is a placeholder (H5MD), here the height
    // from the piston's lowest position to the lid.
    h5::write_vector(box.id(), "edges", {scene.box.width, scene.lid_height() + 0.5 * scene.piston.stroke});
    write_unit(box.id(), "edges", "m");
  }
  {
    auto pos = h5::create_group(g.id(), "position");
    h5::write_int64_vector(pos.id(), "step", step);
    h5::write_vector(pos.id(), "time", time);
    write_unit(pos.id(), "time", "s");
    h5::write_array(pos.id(), "value", xz, {frames.size(), N, 2});
    write_unit(pos.id(), "value", "m");
  }
  const std::string position = "/particles/" + name + "/position/";
  for (const auto& [observable, values, unit] :
       {std::tuple{"piston_z", &piston_z, "m"}, std::tuple{"phase", &phase, ""}}) {
    auto o = h5::create_group(file, "observables/" + name + "/" + observable);
    h5::hard_link(o.id(), position + "step", "step");
    h5::hard_link(o.id(), position + "time", "time");
    h5::write_vector(o.id(), "value", *values);
    if (*unit) write_unit(o.id(), "value", unit);
  }
}

}  // namespace

std::string default_h5md_author() {
  if (const passwd* pw = getpwuid(geteuid()); pw && pw->pw_name && *pw->pw_name) return pw->pw_name;
  return "unknown";
}

void write_h5md_file(const std::string& path, const Result& r, const std::string& author) {
  if (r.snapshots.empty() && r.movie.empty())
    throw InputError(path, "--h5md",
                     "the result holds no snapshots and no movie frames; allowed: a run with [measure] snapshots = { ... } "
                     "or movie_frames = k");
  h5::write_file_atomic(path, [&](hid_t file) {
    write_metadata(file, author.empty() ? default_h5md_author() : author);
    if (!r.snapshots.empty()) write_frames(file, "snapshots", r.snapshots, r.scene);
    if (!r.movie.empty()) write_frames(file, "movie", r.movie, r.scene);
    auto p = h5::create_group(file, "parameters");
    h5::write_attr(p.id(), "level", r.level);
    h5::write_attr(p.id(), "scene_toml", r.scene.source_text);
    std::string overrides;
    for (auto& o : r.scene.overrides) overrides += o + "\n";
    h5::write_attr(p.id(), "overrides", overrides);
    h5::write_attr(p.id(), "diameter", r.scene.grains.diameter);
  });
}

}  // namespace vgas
