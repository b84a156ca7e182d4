#include "core/io/xyz_snapshot.hpp"

#include <fmt/format.h>

#include <sstream>

#include "core/io/result_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas {
namespace {

// The value of key=value (or key="value") in an extended-XYZ comment line; empty when absent.
std::string comment_value(const std::string& line, const std::string& key) {
  const std::string tag = " " + key + "=";
  const auto at = (" " + line).find(tag);
  if (at == std::string::npos) return {};
  std::size_t start = at + tag.size() - 1;  // index in `line`
  if (start < line.size() && line[start] == '"') {
    const auto end = line.find('"', start + 1);
    return line.substr(start + 1, end - start - 1);
  }
  const auto end = line.find(' ', start);
  return line.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace

std::string xyz_text(const Result& r) {
  const Scene& s = r.scene;
  const double L = s.box.width, z0 = -0.5 * s.piston.stroke, H = s.lid_height() - z0, d = s.grains.diameter;
  std::string out;
  for (const Snapshot& snap : r.snapshots) {
    out += fmt::format("{}\n", snap.x.size());
    out += fmt::format("Lattice=\"{:.9g} 0 0 0 {:.9g} 0 0 0 {:.9g}\" Origin=\"0 {:.9g} {:.9g}\" "
                       "Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T F F\" Time={:.17g} phase={:.17g} "
                       "piston_z={:.17g} lid_z={:.17g} level={}\n",
                       L, H, d, z0, -0.5 * d, snap.time, snap.phase, snap.piston_z, s.lid_height(), r.level);
    for (std::size_t i = 0; i < snap.x.size(); ++i)
      out += fmt::format("D {:.17g} {:.17g} 0 {:.9g}\n", snap.x[i], snap.z[i], 0.5 * d);
  }
  return out;
}

void write_xyz_file(const std::string& path, const Result& r) {
  if (r.snapshots.empty())
    throw InputError(path, "--xyz", "the result holds no snapshots; allowed: a run with [measure] snapshots = { ... }");
  write_text_file_atomic(path, xyz_text(r));
}

std::vector<Snapshot> read_xyz_text(const std::string& text) {
  std::vector<Snapshot> frames;
  std::istringstream in(text);
  for (std::string count_line; std::getline(in, count_line);) {
    if (count_line.empty()) continue;
    const long n = std::stol(count_line);
    std::string comment;
    std::getline(in, comment);
    Snapshot s;
    s.time = std::stod(comment_value(comment, "Time"));
    s.phase = std::stod(comment_value(comment, "phase"));
    s.piston_z = std::stod(comment_value(comment, "piston_z"));
    for (long i = 0; i < n; ++i) {
      std::string line, species;
      std::getline(in, line);
      std::istringstream row(line);
      double x = 0, y = 0;
      row >> species >> x >> y;
      s.x.push_back(x);
      s.z.push_back(y);
    }
    frames.push_back(std::move(s));
  }
  return frames;
}

}  // namespace vgas
