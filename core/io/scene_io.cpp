#include "core/io/scene_io.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/io/embedded_default_scene.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/scene_error.hpp"
#include "core/scene/scene_section.hpp"
#include "core/scene/table_reader.hpp"

namespace vgas {
namespace {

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
  // Listing the keys (scene_keys): every law's parameters, not only the default law's.
  if (t.listing())
    for (const auto& other : laws.laws)
      for (const auto& p : other.parameters)
        t.number(p.key, p.fallback, p.range.lo, p.range.hi, p.range.lo_open, p.range.hi_open, p.range.text);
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

// A control character in an override (a newline, a NUL) is refused before TOML sees it: "v = 1\nx = 2"
// parsed as two keys and the second was dropped silently, and a NUL cut the error message short.
// The message shows the text with the character escaped.
void refuse_control_characters(const std::string& assignment) {
  std::string shown;
  bool bad = false;
  for (unsigned char c : assignment) {
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      shown += c == '\n' ? "\\n" : c == '\r' ? "\\r" : fmt::format("\\x{:02x}", c);
      bad = true;
    } else {
      shown += static_cast<char>(c);
    }
  }
  if (bad)
    throw InputError("--set", shown, "holds a newline, NUL or other control character; allowed: one line KEY=VALUE");
}

void apply_override(toml::table& root, const std::string& assignment, const LawCatalog& laws) {
  refuse_control_characters(assignment);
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
  s.box.height = t.optional_number("height", 0, inf, true, false, "height > 0 (m)");
  t.reject_unknown({"width", "gap", "height"});
}

// [grains]: the disks' diameter, mass and the number of layers n (N = n L / d).
void read_grains(TableReader& t, Scene& s) {
  // Bounds far outside any granular gas, so that an absurd value is refused naming its own key
  // (issue 29: diameter = 1e-300 was refused as a box.width problem, mass = 1e300 made every error
  // NaN) [choice].
  s.grains.diameter = t.number("diameter", s.grains.diameter, 1e-9, 10, false, false, "1e-9 <= diameter <= 10 (m)");
  s.grains.mass = t.number("mass", s.grains.mass, 1e-20, 1e6, false, false, "1e-20 <= mass <= 1e6 (kg)");
  s.grains.layers = t.number("layers", s.grains.layers, 0, inf, true, false, "layers > 0");
  t.reject_unknown({"diameter", "mass", "layers"});
}

// [piston]: the drive, stroke A, frequency f and the waveform (core/model/piston.hpp).
void read_piston(TableReader& t, Scene& s) {
  s.piston.stroke = t.number("stroke", s.piston.stroke, 0, inf, false, false, "stroke >= 0 (m; 0 = at rest)");
  // Up to ultrasound; beyond, a level's cycle counts and time steps lose their meaning [choice].
  // Down to one cycle in 1000 s (f = 4.9e-324 gave a lid "room for -210453397406" layers).
  s.piston.frequency = t.number("frequency", s.piston.frequency, 1e-3, 1e6, false, false, "1e-3 <= frequency <= 1e6 (Hz)");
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
  // Well above the piston's bound V <= 1000 m/s (1e300 broke an engine invariant) [choice].
  s.initial.speed = t.optional_number("speed", 0, 1e5, true, false, "0 < speed <= 1e5 (m/s)");
  t.reject_unknown({"region", "speed"});
}

// [run]: run length, seed, precision target and wall-time limit (core/run/stopping_rule.hpp).
void read_run(TableReader& t, Scene& s) {
  RunSpec& r = s.run;
  r.cycles = t.integer("cycles", r.cycles, 1, 100000000);
  r.transient = t.integer("transient", r.transient, 0, 100000000);
  r.seed = static_cast<std::uint64_t>(t.integer("seed", static_cast<int>(r.seed), 0, 2147483647));
  r.rel_error = t.optional_number("rel_error", 0, 1, true, true, "0 < rel_error < 1");
  r.rel_error_of = t.words("rel_error_of", r.rel_error_of, precision_target_observables());
  r.max_cycles = t.integer("max_cycles", r.max_cycles, 1, 100000000);
  r.batches = t.integer("batches", r.batches, 2, 10000);
  r.max_events_per_disk_cycle =
      t.number("max_events_per_disk_cycle", r.max_events_per_disk_cycle, 0, inf, true, false, "> 0");
  r.wall_time = t.optional_number("wall_time", 0, inf, true, false, "wall_time > 0 (s)");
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
  if (auto p = t.sub("closure")) {
    ClosureSpec cs;
    cs.bins = p->integer("bins", s.measure.profiles ? s.measure.profiles->bins : cs.bins, 2, 100000);
    cs.phase_bins = p->integer("phase_bins", cs.phase_bins, 1, 1000);
    cs.samples = p->integer("samples", cs.samples, 1, 1000);
    cs.near_piston_bins = p->integer("near_piston_bins", cs.near_piston_bins, 1, 1000);
    p->reject_unknown({"bins", "phase_bins", "samples", "near_piston_bins"});
    s.measure.closure = cs;
  }
  s.measure.clustering = t.boolean("clustering", false);
  s.measure.movie_frames = t.integer("movie_frames", 0, 0, MeasureSpec::max_movie_frames);
  t.reject_unknown({"profiles", "closure", "snapshots", "time_series", "clustering", "movie_frames"});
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
  // The continuum level has no spin: the closure test's energy balance and fluxes are translational.
  if (s.measure.closure && s.rotation)
    throw InputError(source, "measure.closure",
                     "measures the fields of smooth disks (the continuum level has no spin); allowed: no [rotation] section, "
                     "or no measure.closure");
  const auto& targets = s.run.rel_error_of;
  if (!s.measure.clustering && std::find(targets.begin(), targets.end(), obs::clustering_contrast) != targets.end())
    throw InputError(source, "run.rel_error_of",
                     "names clustering_contrast, which this scene does not measure; allowed: set measure.clustering = "
                     "true, or target other observables");
}

}  // namespace

static void read_sections(TableReader& top, Scene& s, const SceneSections& levels, const LawCatalog& laws);

static Scene read_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides,
                        const SceneSections& levels, const LawCatalog& laws) {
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
  read_sections(top, s, levels, laws);
  check_scene(s, source);
  return s;
}

// Every section of a scene through its reader, in the order of reading; unknown sections refused.
static void read_sections(TableReader& top, Scene& s, const SceneSections& levels, const LawCatalog& laws) {
  const std::string& source = s.source_file;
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
  // The levels' sections, each by its level's reader: after the shared sections, before unknown
  // sections are refused and the shared ones cross-checked (the order of the readers when they were
  // in core/, so that a scene with several errors still reports the same one first).
  std::vector<std::string> known{"box", "grains", "piston", "gravity", "restitution", "wall_restitution",
                                 "rotation", "tc", "initial", "run", "measure"};
  for (const auto& level : levels) {
    if (std::find(known.begin(), known.end(), level.name) != known.end())
      throw std::logic_error("scene section [" + level.name + "] is declared twice");
    known.push_back(level.name);
    auto t = top.sub(level.name);
    TableReader table = t ? std::move(*t) : TableReader(nullptr, level.name, source);  // absent: the defaults
    s.level_sections.set(level.name, level.read(table, s));
  }
  top.reject_unknown(known);
}

std::vector<SceneKey> scene_keys(const SceneSections& levels, const LawCatalog& laws) {
  KeyListing listing;
  Scene s;
  s.source_file = "<scene keys>";
  TableReader top(listing, "", s.source_file);
  read_sections(top, s, levels, laws);
  return listing.keys;
}

Scene parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides,
                  const SceneSections& levels, const LawCatalog& laws) {
  try {
    return read_scene(text, source, overrides, levels, laws);
  } catch (const InputError& e) {
    // A value that came from --set is blamed on --set: the file may not even mention the key.
    if (e.file() == source && !e.key().empty() && overridden(overrides, e.key())) throw InputError("--set", e.key(), e.problem());
    throw;
  }
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides, const SceneSections& levels) {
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
  return parse_scene(text, path, overrides, levels);
}

const std::string& default_scene_text() {
  static const std::string text(embedded_default_scene);
  return text;
}

Scene default_scene(const std::vector<std::string>& overrides, const SceneSections& levels) {
  return parse_scene(default_scene_text(), "<embedded default>", overrides, levels);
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
  if (s.measure.closure)
    m["closure"] = {{"bins", s.measure.closure->bins}, {"phase_bins", s.measure.closure->phase_bins},
                    {"samples", s.measure.closure->samples}, {"near_piston_bins", s.measure.closure->near_piston_bins}};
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

std::string describe_scene(const Scene& s, const SceneSections& levels) {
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
  line("closure fields", s.measure.closure ? fmt::format("{} bins, {} phase windows, {} samples per window", s.measure.closure->bins,
                                                         s.measure.closure->phase_bins, s.measure.closure->samples) : "off");
  line("snapshots", s.measure.snapshots ? fmt::format("{} at phase {:g}", s.measure.snapshots->count,
                                                      s.measure.snapshots->phase) : "off");
  line("time series", s.measure.time_series ? fmt::format("every {:g} s", s.measure.time_series->interval) : "off");
  line("clustering", s.measure.clustering ? "on" : "off");
  line("movie", s.measure.movie_frames > 0 ? fmt::format("{} frames of one cycle after the transient", s.measure.movie_frames) : "off");
  for (const auto& level : levels)
    if (level.describe)
      for (const auto& [label, text] : level.describe(s)) line(label, text);
  line("run", s.run.rel_error ? fmt::format("until stderr(X)/X < {:g} for X = {} (max {} cycles), {} transient",
                                            *s.run.rel_error, fmt::join(s.run.rel_error_of, ", "), s.run.max_cycles,
                                            s.run.transient)
                              : fmt::format("{} cycles after {} transient, seed {}", s.run.cycles, s.run.transient, s.run.seed));
  return out;
}

}  // namespace vgas
