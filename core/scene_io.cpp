#include "core/scene_io.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/cycle_ledger.hpp"
#include "core/embedded_default_scene.hpp"
#include "core/errors.hpp"

namespace vgas {
namespace {

// Reads one table, remembering which keys were used so that unknown keys can be rejected.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string path, const std::string& file)
      : table_(table), path_(std::move(path)), file_(file) {}

  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  double number(const std::string& key, double fallback, double lo, double hi, bool lo_open, bool hi_open,
                const std::string& range_text) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    double v;
    if (auto i = node->as_integer()) v = static_cast<double>(i->get());
    else if (auto f = node->as_floating_point()) v = f->get();
    else fail(key, node, "must be a number; allowed: " + range_text);
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (!ok) fail(key, node, fmt::format("{} is out of range; allowed: {}", v, range_text));
    return v;
  }
  int integer(const std::string& key, int fallback, long long lo, long long hi) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    auto i = node->as_integer();
    const std::string range = fmt::format("an integer in [{}, {}]", lo, hi);
    if (!i) fail(key, node, "must be an integer; allowed: " + range);
    if (i->get() < lo || i->get() > hi) fail(key, node, fmt::format("{} is out of range; allowed: {}", i->get(), range));
    return static_cast<int>(i->get());
  }
  std::string word(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    auto s = node->as_string();
    std::string list;
    for (auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    if (!s) fail(key, node, "must be a string; allowed: " + list);
    for (auto& a : allowed)
      if (s->get() == a) return a;
    fail(key, node, fmt::format("\"{}\" is not allowed; allowed: {}", s->get(), list));
  }
  // One allowed word or an array of them ("P" or ["P", "N_c"]); no word twice, at least one.
  std::vector<std::string> words(const std::string& key, const std::vector<std::string>& fallback,
                                 const std::vector<std::string>& allowed) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    std::string list;
    for (auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    std::vector<const toml::node*> items;
    if (auto arr = node->as_array())
      for (auto& item : *arr) items.push_back(&item);
    else
      items.push_back(node);
    if (items.empty()) fail(key, node, "must name at least one; allowed: " + list);
    std::vector<std::string> out;
    for (const toml::node* item : items) {
      auto s = item->as_string();
      if (!s) fail(key, node, "must be a string or an array of strings; allowed: " + list);
      if (std::find(allowed.begin(), allowed.end(), s->get()) == allowed.end())
        fail(key, node, fmt::format("\"{}\" is not allowed; allowed: {}", s->get(), list));
      if (std::find(out.begin(), out.end(), s->get()) != out.end())
        fail(key, node, fmt::format("\"{}\" is named twice; allowed: each of {} at most once", s->get(), list));
      out.push_back(s->get());
    }
    return out;
  }
  bool boolean(const std::string& key, bool fallback) {
    const toml::node* node = take(key);
    if (!node) return fallback;
    auto b = node->as_boolean();
    if (!b) fail(key, node, "must be true or false");
    return b->get();
  }
  // A sub-table (inline or not); `true` also switches on a sub-table with default values.
  std::optional<TableReader> sub(const std::string& key) {
    const toml::node* node = take(key);
    if (!node) return std::nullopt;
    if (auto b = node->as_boolean()) {
      if (b->get()) return TableReader(nullptr, child(key), file_);
      return std::nullopt;
    }
    auto t = node->as_table();
    if (!t) fail(key, node, "must be a table such as { bins = 60 }, or true for the defaults");
    return TableReader(t, child(key), file_);
  }
  void reject_unknown(const std::vector<std::string>& known_for_message) {
    if (!table_) return;
    for (auto&& [k, node] : *table_) {
      const std::string key(k.str());
      if (!used_.count(key)) {
        std::string list;
        for (auto& a : known_for_message) list += (list.empty() ? "" : ", ") + a;
        fail(key, &node, "unknown key; allowed keys here: " + list);
      }
    }
  }
  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& why) const {
    if (!node && table_) node = table_->get(key);  // cross-key checks: still point at the key's line
    const int line = node ? static_cast<int>(node->source().begin.line) : 0;
    throw InputError(file_, child(key), why, line);
  }
  const std::string& path() const { return path_; }
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node* take(const std::string& key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }
  const toml::table* table_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> used_;
};

// A [restitution] or [wall_restitution] section: `law` picks an entry of the catalogue, whose
// parameters are read and range-checked here; a parameter of another law is named as such.
RestitutionLaw read_law(TableReader& t, const LawCatalog& laws) {
  const LawEntry& law = *laws.find(t.word("law", laws.fallback, laws.keys()));
  std::vector<std::string> own{"law"};
  for (const auto& p : law.parameters) own.push_back(p.key);
  std::string own_text;
  for (std::size_t k = 1; k < own.size(); ++k) own_text += (k > 1 ? ", " : "") + own[k];
  std::vector<double> values;
  for (const auto& p : law.parameters)
    values.push_back(t.number(p.key, p.fallback, p.range.lo, p.range.hi, p.range.lo_open, p.range.hi_open, p.range.text));
  for (const auto& other : laws.laws) {
    if (other.key == law.key) continue;
    std::vector<std::string> foreign;
    for (const auto& p : other.parameters)
      if (t.has(p.key) && !law.has(p.key)) foreign.push_back(p.key);
    if (foreign.empty()) continue;
    std::string names;
    for (const auto& p : other.parameters)
      if (!law.has(p.key)) names += (names.empty() ? "" : " and ") + p.key;
    t.fail(foreign.front(), nullptr,
           fmt::format("{} belong{} to law = \"{}\"; allowed with law = \"{}\": {}", names,
                       names.find(" and ") == std::string::npos ? "s" : "", other.key, law.key,
                       own_text.empty() ? std::string("(no parameters)") : own_text));
  }
  std::vector<std::string> known{"law"};
  for (const auto& other : laws.laws)
    for (const auto& p : other.parameters)
      if (std::find(known.begin(), known.end(), p.key) == known.end()) known.push_back(p.key);
  t.reject_unknown(known);
  return law.make(values);
}

// The value of an override as TOML ("v = VALUE"), or else as a bare word (a string). A word that is
// no TOML string either (a quote, a backslash, invalid UTF-8: found by fuzz/fuzz_set_override)
// escaped as toml::parse_error instead of an InputError naming the flag.
toml::table parse_override_value(const std::string& key, const std::string& value) {
  try {
    return toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
  }
  try {
    return toml::parse("v = \"" + value + "\"");
  } catch (const toml::parse_error& e) {
    throw InputError("--set", key,
                     fmt::format("the value is neither TOML nor a plain word ({}); allowed: a number, true or false, a "
                                 "\"quoted string\" or a word without quotes, backslashes or control characters",
                                 e.description()));
  }
}

void apply_override(toml::table& root, const std::string& assignment, const LawCatalog& laws) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", assignment, "expected KEY=VALUE, e.g. piston.frequency=20");
  std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  key = trim(key);
  value = trim(value);
  const toml::table parsed = parse_override_value(key, value);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.size() < 2) throw InputError("--set", key, "expected SECTION.KEY, e.g. piston.frequency");
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = t->get(parts[i]);
    if (!next) {
      t->insert(parts[i], toml::table{});
      next = t->get(parts[i]);
    } else if (next->is_boolean()) {  // e.g. profiles = true, then --set measure.profiles.bins=40
      t->insert_or_assign(parts[i], toml::table{});
      next = t->get(parts[i]);
    }
    t = next->as_table();
    if (!t) throw InputError("--set", key, "'" + parts[i] + "' is not a section");
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
  // Switching the restitution law from the command line drops the file's parameters of the other
  // law (e.g. --set restitution.law=constant on a file with r0 and v0); override nodes have no line.
  if (parts.back() == "law") {
    const auto* law = t->get_as<std::string>("law");
    const LawEntry* chosen = law ? laws.find(law->get()) : nullptr;
    for (const auto& other : laws.laws)
      for (const auto& p : other.parameters) {
        const toml::node* n = t->get(p.key);
        if (chosen && !chosen->has(p.key) && n && n->source().begin.line > 0) t->erase(p.key);
      }
  }
}

}  // namespace

namespace {

constexpr double inf = 1e300;  // "no upper bound" for TableReader::number

// [box]: the width L and the lid: its gap above the piston's top or its height.
void read_box(TableReader& t, Scene& s) {
  s.box.width = t.number("width", s.box.width, 0, inf, true, false, "width > 0 (m)");
  if (t.has("height") && t.has("gap")) t.fail("height", nullptr, "give either gap or height, not both");
  s.box.gap = t.number("gap", s.box.gap, 0, inf, true, false, "gap > 0 (m)");
  if (t.has("height")) s.box.height = t.number("height", 0, 0, inf, true, false, "height > 0 (m)");
  t.reject_unknown({"width", "gap", "height"});
}

// [grains]: the disks' diameter, mass and the number of layers n (N = n L / d).
void read_grains(TableReader& t, Scene& s) {
  s.grains.diameter = t.number("diameter", s.grains.diameter, 0, inf, true, false, "diameter > 0 (m)");
  s.grains.mass = t.number("mass", s.grains.mass, 0, inf, true, false, "mass > 0 (kg)");
  s.grains.layers = t.number("layers", s.grains.layers, 0, inf, true, false, "layers > 0");
  t.reject_unknown({"diameter", "mass", "layers"});
}

// [piston]: the drive, stroke A, frequency f and the waveform (core/piston.hpp).
void read_piston(TableReader& t, Scene& s) {
  s.piston.stroke = t.number("stroke", s.piston.stroke, 0, inf, false, false, "stroke >= 0 (m; 0 = at rest)");
  // Up to ultrasound; beyond, a level's cycle counts and time steps lose their meaning [choice].
  s.piston.frequency = t.number("frequency", s.piston.frequency, 0, 1e6, true, false, "frequency > 0 and <= 1e6 (Hz)");
  const std::string waveform = t.word("waveform", ParabolicPiston::key, waveform_keys());
  s.piston.waveform = waveform_key(make_piston(waveform, s.piston.stroke, s.piston.frequency));
  t.reject_unknown({"stroke", "frequency", "waveform"});
}

// [gravity]: present means on (g defaults to 9.8 m/s^2); absent, no gravity at all.
void read_gravity(TableReader& t, Scene& s) {
  s.gravity = GravitySpec{t.number("g", 9.8, 0, inf, false, false, "g >= 0 (m/s^2)")};
  t.reject_unknown({"g"});
}

// [rotation]: rough disks (spin), the tangential restitution and the moment of inertia factor.
void read_rotation(TableReader& t, Scene& s) {
  RotationSpec r;
  r.tangential = t.number("tangential", r.tangential, -1, 1, false, false, "-1 <= tangential <= 1");
  r.inertia = t.number("inertia", r.inertia, 0, 1, true, false, "0 < inertia <= 1 (q in I = q m (d/2)^2)");
  t.reject_unknown({"tangential", "inertia"});
  s.rotation = r;
}

// [tc]: the TC model against inelastic collapse (particles only).
void read_tc(TableReader& t, Scene& s) {
  s.tc = TcSpec{t.number("time", 1e-5, 0, inf, true, false, "time > 0 (s)")};
  t.reject_unknown({"time"});
}

// [initial]: where the disks start and their initial speed scale.
void read_initial(TableReader& t, Scene& s) {
  s.initial.region = t.word("region", "bed", {"bed", "box"}) == "box" ? InitialSpec::Region::box
                                                                      : InitialSpec::Region::bed;
  if (t.has("speed")) s.initial.speed = t.number("speed", 0, 0, inf, true, false, "speed > 0 (m/s)");
  t.reject_unknown({"region", "speed"});
}

// [run]: run length, seed, precision target and wall-time limit (core/stopping_rule.hpp).
void read_run(TableReader& t, Scene& s) {
  RunSpec& r = s.run;
  r.cycles = t.integer("cycles", r.cycles, 1, 100000000);
  r.transient = t.integer("transient", r.transient, 0, 100000000);
  r.seed = static_cast<std::uint64_t>(t.integer("seed", static_cast<int>(r.seed), 0, 2147483647));
  if (t.has("rel_error")) r.rel_error = t.number("rel_error", 0, 0, 1, true, true, "0 < rel_error < 1");
  r.rel_error_of = t.words("rel_error_of", r.rel_error_of, CycleLedger::target_observables());
  r.max_cycles = t.integer("max_cycles", r.max_cycles, 1, 100000000);
  r.batches = t.integer("batches", r.batches, 2, 10000);
  r.max_events_per_disk_cycle =
      t.number("max_events_per_disk_cycle", r.max_events_per_disk_cycle, 0, inf, true, false, "> 0");
  if (t.has("wall_time")) r.wall_time = t.number("wall_time", 0, 0, inf, true, false, "wall_time > 0 (s)");
  t.reject_unknown({"cycles", "transient", "seed", "rel_error", "rel_error_of", "max_cycles", "batches",
                     "max_events_per_disk_cycle", "wall_time"});
  if (r.cycles < r.batches && !r.rel_error)
    t.fail("cycles", nullptr, fmt::format("{} cycles cannot make {} batches; allowed: cycles >= batches", r.cycles, r.batches));
}

// [measure]: the optional measurements; each costs only when asked for.
void read_measure(TableReader& t, Scene& s) {
  if (auto p = t.sub("profiles")) {
    ProfileSpec ps;
    ps.bins = p->integer("bins", ps.bins, 1, 100000);
    ps.phase_bins = p->integer("phase_bins", ps.phase_bins, 0, 1000);
    p->reject_unknown({"bins", "phase_bins"});
    s.measure.profiles = ps;
  }
  if (auto p = t.sub("snapshots")) {
    SnapshotSpec ss;
    ss.phase = p->number("phase", ss.phase, 0, 1, false, true, "0 <= phase < 1 (0 = piston lowest)");
    ss.count = p->integer("count", ss.count, 1, 100000);
    p->reject_unknown({"phase", "count"});
    s.measure.snapshots = ss;
  }
  if (auto p = t.sub("time_series")) {
    TimeSeriesSpec ts;
    ts.interval = p->number("interval", ts.interval, 0, inf, true, false, "interval > 0 (s)");
    p->reject_unknown({"interval"});
    s.measure.time_series = ts;
  }
  s.measure.clustering = t.boolean("clustering", false);
  s.measure.movie_frames = t.integer("movie_frames", 0, 0, MeasureSpec::max_movie_frames);
  t.reject_unknown({"profiles", "snapshots", "time_series", "clustering", "movie_frames"});
}

// [dsmc]: the DSMC level's knobs (docs/dsmc.md).
void read_dsmc(TableReader& t, Scene& s) {
  DsmcSpec& d = s.dsmc;
  d.sim_per_real = t.number("sim_per_real", d.sim_per_real, 1, 1e6, false, false, "sim_per_real >= 1");
  d.cell_per_mfp = t.number("cell_per_mfp", d.cell_per_mfp, 0, 100, true, false, "0 < cell_per_mfp <= 100");
  d.dt_per_collision = t.number("dt_per_collision", d.dt_per_collision, 0, 10, true, false, "0 < dt_per_collision <= 10");
  d.steps_per_period = t.integer("steps_per_period", d.steps_per_period, 10, 10000000);
  d.min_per_cell = t.integer("min_per_cell", d.min_per_cell, 2, 1000000);
  d.cells_x = t.integer("cells_x", d.cells_x, 0, 100000);
  t.reject_unknown({"sim_per_real", "cell_per_mfp", "dt_per_collision", "steps_per_period", "min_per_cell", "cells_x"});
}

// [hydro]: the continuum level's knobs (docs/hydro.md).
void read_hydro(TableReader& t, Scene& s) {
  HydroSpec& h = s.hydro;
  h.cells = t.integer("cells", h.cells, 10, 1000000);
  h.grading = t.number("grading", h.grading, 1, 1e6, false, false, "grading >= 1");
  h.tolerance = t.number("tolerance", h.tolerance, 0, 1e-2, true, false, "0 < tolerance <= 1e-2");
  h.sonine = t.boolean("sonine", h.sonine);
  h.bottom = t.word("bottom", "mean", {"mean", "lowest"}) == "lowest" ? HydroSpec::Bottom::lowest
                                                                         : HydroSpec::Bottom::mean;
  const std::string model = t.word("model", "auto", {"auto", "steady", "cycle"});
  h.model = model == "steady" ? HydroSpec::Model::steady
            : model == "cycle" ? HydroSpec::Model::cycle
                               : HydroSpec::Model::automatic;
  h.time_tolerance = t.number("time_tolerance", h.time_tolerance, 0, 1e-2, true, false, "0 < time_tolerance <= 1e-2");
  h.periodic_tolerance =
      t.number("periodic_tolerance", h.periodic_tolerance, 0, 1e-1, true, false, "0 < periodic_tolerance <= 0.1");
  t.reject_unknown({"cells", "grading", "tolerance", "sonine", "bottom", "model", "time_tolerance",
                     "periodic_tolerance"});
}

// [particles]: the event-driven level's neighbour structure.
void read_particles(TableReader& t, Scene& s) {
  const std::string n = t.word("neighbours", "auto", {"auto", "cells", "lists"});
  s.particles.neighbours = n == "cells"   ? ParticlesSpec::Neighbours::cells
                           : n == "lists" ? ParticlesSpec::Neighbours::lists
                                          : ParticlesSpec::Neighbours::automatic;
  t.reject_unknown({"neighbours"});
}

// Cross-checks between sections: the disks must be countable, the bed must fit, the drive be physical.
void check_scene(const Scene& s, const std::string& source) {
  const double d = s.grains.diameter;
  // N is an int everywhere; a larger value wrapped (a valid-looking scene ran with N = 4). The key
  // blamed is the larger factor of N = n (L / d).
  const double disks = std::round(s.grains.layers * s.box.width / d);
  if (!(disks <= static_cast<double>(std::numeric_limits<int>::max())))
    throw InputError(source, s.grains.layers * d > s.box.width ? "grains.layers" : "box.width",
                     fmt::format("gives N = round(n L / d) = {:.4g} disks (n = {:g}, L = {:g} m, d = {:g} m); allowed: "
                                 "N <= 2^31 - 1 = {}", disks, s.grains.layers, s.box.width, d, std::numeric_limits<int>::max()));
  if (s.disk_count() < 1)
    throw InputError(source, "grains.layers",
                     fmt::format("gives N = round(n L / d) = 0 disks; allowed: layers >= {:.3g}", 0.5 * d / s.box.width));
  if (s.lid_gap() <= d)
    throw InputError(source, s.box.height ? "box.height" : "box.gap",
                     fmt::format("the lid is {:.4g} m above the piston's top, not more than one diameter ({:.4g} m); "
                                 "allowed: h > d", s.lid_gap(), d));
  const double packed = s.disk_count() * M_PI * d * d / 4.0 / (s.box.width * (s.lid_gap() - 0.0));
  if (packed >= 0.8)
    throw InputError(source, s.box.height ? "box.height" : "grains.layers",
                     fmt::format("the bed cannot fit under the lid: area fraction {:.3f} with the piston at its top; "
                                 "allowed: < 0.8", packed));
  // [choice] Grains hit at more than ~1 km/s shatter or melt: the hard-disk model and every r(v)
  // law mean nothing there, and the levels' step counts grow with V (an absurd frequency ended in a
  // vector length error inside the hydro level).
  if (s.piston_speed() > 1000.0)
    throw InputError(source, "piston.frequency",
                     fmt::format("gives a maximum piston speed V = {:.4g} m/s (A = {:g} m, f = {:g} Hz); allowed: V <= 1000 m/s",
                                 s.piston_speed(), s.piston.stroke, s.piston.frequency));
  if (s.box.width < 3 * d)
    throw InputError(source, "box.width", fmt::format("{} m is narrower than 3 diameters; allowed: width >= 3 d", s.box.width));
}

}  // namespace

static Scene read_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides,
                        const LawCatalog& laws) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, "", std::string(e.description()), static_cast<int>(e.source().begin.line));
  }
  for (auto& o : overrides) apply_override(root, o, laws);

  Scene s;
  s.source_file = source;
  s.source_text = text;
  s.overrides = overrides;

  TableReader top(&root, "", source);
  if (auto t = top.sub("box")) read_box(*t, s);
  if (auto t = top.sub("grains")) read_grains(*t, s);
  if (auto t = top.sub("piston")) read_piston(*t, s);
  if (auto t = top.sub("gravity")) read_gravity(*t, s);
  if (auto t = top.sub("restitution")) s.restitution = read_law(*t, laws);
  if (auto t = top.sub("wall_restitution")) s.wall_restitution = read_law(*t, laws);
  if (auto t = top.sub("rotation")) read_rotation(*t, s);
  if (auto t = top.sub("tc")) read_tc(*t, s);
  if (auto t = top.sub("initial")) read_initial(*t, s);
  if (auto t = top.sub("run")) read_run(*t, s);
  if (auto t = top.sub("measure")) read_measure(*t, s);
  if (auto t = top.sub("dsmc")) read_dsmc(*t, s);
  if (auto t = top.sub("hydro")) read_hydro(*t, s);
  if (auto t = top.sub("particles")) read_particles(*t, s);
  top.reject_unknown({"box", "grains", "piston", "gravity", "restitution", "wall_restitution", "rotation", "tc",
                      "initial", "run", "measure", "dsmc", "hydro", "particles"});

  check_scene(s, source);
  return s;
}

// Whether `key` ("section.key", or a table such as "measure.profiles") was given a value, or one of
// its keys a value, by one of the --set overrides.
static bool overridden(const std::vector<std::string>& overrides, const std::string& key) {
  for (auto& o : overrides) {
    const std::string k = o.substr(0, o.find('='));
    const auto a = k.find_first_not_of(" \t"), b = k.find_last_not_of(" \t");
    if (a == std::string::npos) continue;
    const std::string given = k.substr(a, b - a + 1);
    if (given == key || given.rfind(key + ".", 0) == 0) return true;
  }
  return false;
}

Scene parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides,
                  const LawCatalog& laws) {
  try {
    return read_scene(text, source, overrides, laws);
  } catch (const InputError& e) {
    // A value that came from --set is blamed on --set: the file may not even mention the key.
    if (e.file() == source && !e.key().empty() && overridden(overrides, e.key())) throw InputError("--set", e.key(), e.problem());
    throw;
  }
}

void throw_scene_error(const Scene& scene, const std::string& key, const std::string& problem) {
  throw InputError(overridden(scene.overrides, key) ? "--set" : scene.source_file, key, problem);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  // A directory opens fine as a stream and reads as empty: it ran the built-in defaults. Regular
  // files, pipes and terminals (e.g. <(generate_scene) or /dev/stdin) are read.
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, "", std::string("cannot open the scene file (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError(path, "", "is a directory; allowed: a scene TOML file");
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode) && !S_ISCHR(st.st_mode))
    throw InputError(path, "", "is not a regular file, a pipe or a terminal; allowed: a scene TOML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the scene file");
  // A scene is a few kB; a never-ending stream (/dev/zero, `yes |`) would be read until memory
  // runs out, so reading stops one byte past the limit.
  constexpr std::size_t limit = 1 << 20;
  std::string text(limit + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(path, "", "cannot read the scene file");
  if (text.size() > limit) throw InputError(path, "", "is longer than 1 MiB (a scene is a small TOML file); allowed: at most 1048576 bytes");
  return parse_scene(text, path, overrides);
}

const std::string& default_scene_text() {
  static const std::string text(embedded_default_scene);
  return text;
}

Scene default_scene(const std::vector<std::string>& overrides) {
  return parse_scene(default_scene_text(), "<embedded default>", overrides);
}

nlohmann::json scene_to_json(const Scene& s) {
  using nlohmann::json;
  auto law_json = [](const RestitutionLaw& law) {
    json j{{"law", std::string(law.key())}};
    for (const auto& [key, value] : law.parameters()) j[key] = value;
    return j;
  };
  json j;
  j["box"] = {{"width", s.box.width}, {"gap", s.lid_gap() - s.bed_height()}, {"height", s.lid_gap()}};
  j["grains"] = {{"diameter", s.grains.diameter}, {"mass", s.grains.mass}, {"layers", s.grains.layers}};
  j["piston"] = {{"stroke", s.piston.stroke}, {"frequency", s.piston.frequency},
                 {"waveform", std::string(s.piston.waveform)}};
  if (s.gravity) j["gravity"] = {{"g", s.gravity->g}};
  j["restitution"] = law_json(s.restitution);
  if (s.wall_restitution) j["wall_restitution"] = law_json(*s.wall_restitution);
  if (s.rotation) j["rotation"] = {{"tangential", s.rotation->tangential}, {"inertia", s.rotation->inertia}};
  if (s.tc) j["tc"] = {{"time", s.tc->time}};
  j["run"] = {{"cycles", s.run.cycles}, {"transient", s.run.transient}, {"seed", s.run.seed},
              {"batches", s.run.batches}, {"max_cycles", s.run.max_cycles}};
  if (s.run.rel_error) j["run"]["rel_error"] = *s.run.rel_error, j["run"]["rel_error_of"] = s.run.rel_error_of;
  json m = json::object();
  if (s.measure.profiles) m["profiles"] = {{"bins", s.measure.profiles->bins}, {"phase_bins", s.measure.profiles->phase_bins}};
  if (s.measure.snapshots) m["snapshots"] = {{"phase", s.measure.snapshots->phase}, {"count", s.measure.snapshots->count}};
  if (s.measure.time_series) m["time_series"] = {{"interval", s.measure.time_series->interval}};
  m["clustering"] = s.measure.clustering;
  // Only when asked: a scene without frames writes the same result file as before the key existed.
  if (s.measure.movie_frames > 0) m["movie_frames"] = s.measure.movie_frames;
  j["measure"] = m;
  j["derived"] = {{"N", s.disk_count()},           {"h0", s.bed_height()},
                  {"h", s.lid_gap()},              {"z_lid", s.lid_height()},
                  {"area_fraction", s.area_fraction()}, {"V", s.piston_speed()},
                  {"Gamma", std::isfinite(s.reduced_acceleration()) ? json(s.reduced_acceleration()) : json(nullptr)},
                  {"knudsen", s.knudsen_estimate()}};
  return j;
}

std::string describe_scene(const Scene& s) {
  std::string out;
  auto line = [&out](const std::string& a, const std::string& b) { out += fmt::format("  {:<26} {}\n", a, b); };
  out += fmt::format("scene {}\n", s.source_file);
  line("disks N", fmt::format("{}  (n = {:g} layers, L = {:g} m, d = {:g} m)", s.disk_count(), s.grains.layers,
                              s.box.width, s.grains.diameter));
  line("bed at rest h0", fmt::format("{:.4g} m", s.bed_height()));
  line("lid gap h", fmt::format("{:.4g} m above the piston's top (h - h0 = {:.4g} m)", s.lid_gap(), s.lid_gap() - s.bed_height()));
  line("lid height z_lid", fmt::format("{:.4g} m", s.lid_height()));
  line("area fraction", fmt::format("{:.4f} (N pi d^2/4 over L z_lid)", s.area_fraction()));
  line("piston", fmt::format("{} waveform, A = {:g} m, f = {:g} Hz", s.piston.waveform,
                             s.piston.stroke, s.piston.frequency));
  line("max piston speed V", fmt::format("{:.4g} m/s", s.piston_speed()));
  line("Gamma = a_max / g", std::isfinite(s.reduced_acceleration()) ? fmt::format("{:.4g}", s.reduced_acceleration())
                                                                     : std::string("(no gravity)"));
  line("Knudsen (estimate)", fmt::format("{:.3g} (mean free path at mean density / z_lid)", s.knudsen_estimate()));
  out += "effects:\n";
  line("gravity", s.gravity ? fmt::format("on, g = {:g} m/s^2", s.gravity->g) : "off");
  line("restitution (disks)", s.restitution.describe());
  line("restitution (walls)", s.wall_restitution ? s.wall_restitution->describe() : "same as disks");
  line("rotation", s.rotation ? fmt::format("on, r_t = {:g}, q = {:g}", s.rotation->tangential, s.rotation->inertia) : "off");
  line("TC model", s.tc ? fmt::format("on, t_c = {:g} s", s.tc->time) : "off");
  line("profiles", s.measure.profiles ? fmt::format("{} bins, {} phase bins", s.measure.profiles->bins,
                                                    s.measure.profiles->phase_bins) : "off");
  line("snapshots", s.measure.snapshots ? fmt::format("{} at phase {:g}", s.measure.snapshots->count,
                                                      s.measure.snapshots->phase) : "off");
  line("time series", s.measure.time_series ? fmt::format("every {:g} s", s.measure.time_series->interval) : "off");
  line("clustering", s.measure.clustering ? "on" : "off");
  line("movie", s.measure.movie_frames > 0 ? fmt::format("{} frames of one cycle after the transient", s.measure.movie_frames) : "off");
  line("continuum model", s.hydro_resolves_cycle() ? "cycle-resolved (moving piston)" : "steady (time-averaged)");
  line("run", s.run.rel_error ? fmt::format("until stderr(X)/X < {:g} for X = {} (max {} cycles), {} transient",
                                            *s.run.rel_error, fmt::join(s.run.rel_error_of, ", "), s.run.max_cycles,
                                            s.run.transient)
                              : fmt::format("{} cycles after {} transient, seed {}", s.run.cycles, s.run.transient, s.run.seed));
  return out;
}

}  // namespace vgas
