#include "compare/scan_store.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <filesystem>
#include <sstream>

#include "compare/levels.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (auto& l : lines) s += l + "\n";
  return s;
}

// The points of a scan file. A point whose datasets fail their Fletcher32 checksum (or cannot be
// read) goes to `corrupt` with the reason when that is given, else the read throws naming it.
std::map<std::string, Result> read_points(hid_t file, const std::string& path,
                                          std::map<std::string, std::string>* corrupt = nullptr) {
  std::map<std::string, Result> out;
  if (!h5::exists(file, "points")) return out;
  auto points = h5::open_group(file, "points");
  for (auto& level : h5::children(points.id())) {
    auto lg = h5::open_group(points.id(), level);
    for (auto& name : h5::children(lg.id())) {
      const std::string key = level + "/" + name;
      try {
        auto g = h5::open_group(lg.id(), name);
        out[key] = read_result(g.id(), scene_sections());
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        if (!corrupt) throw RuntimeFailure(path + ": point " + key + " cannot be read (" + e.what() + ")");
        (*corrupt)[key] = e.what();
      }
    }
  }
  return out;
}

}  // namespace

std::string canonical_overrides(const std::vector<std::string>& overrides) {
  auto trim = [](const std::string& s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  std::map<std::string, std::string> last;
  for (auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos) last[trim(o)] = "";
    else last[trim(o.substr(0, eq))] = trim(o.substr(eq + 1));
  }
  std::string s;
  for (auto& [k, v] : last) s += k + "=" + v + "\n";
  return s;
}

ScanStore::ScanStore(std::string path, const Scene& base, std::string point_settings, bool keep_incomplete)
    : path_(std::move(path)), lock_(path_), base_(base), point_settings_(std::move(point_settings)), keep_incomplete_(keep_incomplete) {
  if (!std::filesystem::exists(path_)) return;
  auto file = h5::open_file_readonly(path_);
  if (!h5::has_attr(file.id(), "kind") || h5::read_attr_string(file.id(), "kind") != "scan")
    throw InputError(path_, "--out", "exists and is not a vgas scan file; allowed: a new path or an earlier scan");
  const std::string toml = h5::read_attr_string(file.id(), "base_toml");
  const std::string overrides = h5::read_attr_string(file.id(), "base_overrides");
  std::vector<std::string> stored;
  std::stringstream lines(overrides);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) stored.push_back(line);
  if (toml != base.source_text || canonical_overrides(stored) != canonical_overrides(base.overrides))
    throw InputError(path_, "--out",
                     "holds a scan of a different scene (or different --set values); allowed: the same scene "
                     "and overrides to resume, or another --out path");
  // Files written before the settings were stored hold "" (no precision target).
  const std::string settings = h5::has_attr(file.id(), "point_settings") ? h5::read_attr_string(file.id(), "point_settings") : "";
  auto shown = [](const std::string& s) { return s.empty() ? std::string("none") : s; };
  if (settings != point_settings_)
    throw InputError(path_, "--out",
                     fmt::format("holds points computed with other settings ({}) than this command's ({}); a scan file "
                                 "holds points of one precision target only: allowed: the same settings to resume, or "
                                 "another --out path",
                                 shown(settings), shown(point_settings_)));
  std::map<std::string, std::string> corrupt;
  results_ = read_points(file.id(), path_, &corrupt);
  for (auto& [key, why] : corrupt)
    fmt::print(stderr, "vgas: {}: point {} fails its checksum or cannot be read ({}); it is computed again\n", path_, key, why);
  loaded_ = static_cast<int>(results_.size());
}

bool ScanStore::has(const std::string& key) const {
  std::lock_guard lock(mutex_);
  const auto it = results_.find(key);
  return it != results_.end() && (it->second.complete || keep_incomplete_);
}

int ScanStore::incomplete_stored() const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (auto& [k, r] : results_) n += !r.complete;
  return n;
}

void ScanStore::add(const std::string& key, Result result) {
  std::lock_guard lock(mutex_);
  results_[key] = std::move(result);
  write_locked();
}

void ScanStore::set_fits(std::vector<ExponentFit> fits) {
  std::lock_guard lock(mutex_);
  fits_ = std::move(fits);
  write_locked();
}

std::map<std::string, Result> ScanStore::results() const {
  std::lock_guard lock(mutex_);
  return results_;
}

void ScanStore::write_locked() const {
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  h5::write_file_atomic(path_, [&](hid_t file) {
    h5::write_attr(file, "kind", std::string("scan"));
    h5::write_attr(file, "version", std::string(VGAS_VERSION));
    h5::write_attr(file, "base_toml", base_.source_text);
    h5::write_attr(file, "base_source", base_.source_file);
    h5::write_attr(file, "base_overrides", joined(base_.overrides));
    h5::write_attr(file, "point_settings", point_settings_);
    auto points = h5::create_group(file, "points");
    for (auto& [key, r] : results_) {
      auto g = h5::create_group(points.id(), key);  // "<level>/n=..,f=.."
      h5::write_attr(g.id(), "layers", r.scene.grains.layers);
      h5::write_attr(g.id(), "frequency", r.scene.piston.frequency);
      h5::write_attr(g.id(), "V", r.scene.piston_speed());
      write_result(g.id(), r);
    }
    if (!fits_.empty()) {
      // /fits/<level>/<observable>: one row per n.
      std::map<std::pair<std::string, std::string>, std::vector<const ExponentFit*>> rows;
      for (auto& f : fits_) rows[{f.level, f.observable}].push_back(&f);
      auto fg = h5::create_group(file, "fits");
      for (auto& [k, list] : rows) {
        auto g = h5::create_group(fg.id(), k.first + "/" + k.second);
        std::vector<double> n, theta, err, resid, ok;
        for (auto* f : list) {
          n.push_back(f->layers), theta.push_back(f->fit.theta), err.push_back(f->fit.theta_stderr);
          resid.push_back(f->fit.max_log_residual), ok.push_back(f->fit.is_power_law ? 1 : 0);
        }
        h5::write_vector(g.id(), "layers", n);
        h5::write_vector(g.id(), "theta", theta);
        h5::write_vector(g.id(), "theta_stderr", err);
        h5::write_vector(g.id(), "max_log_residual", resid);
        h5::write_vector(g.id(), "is_power_law", ok);
      }
    }
  });
}

std::map<std::string, Result> read_scan_points(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "no such scan file");
  auto file = h5::open_file_readonly(path);
  return read_points(file.id(), path);
}

}  // namespace vgas::compare
