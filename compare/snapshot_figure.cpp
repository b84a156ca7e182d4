#include "compare/snapshot_figure.hpp"

#include <fmt/format.h>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {

std::string snapshot_rows(const Snapshot& s, const Scene& scene) {
  const double L = scene.box.width, r = 0.5 * scene.grains.diameter;
  std::string data;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    data += fmt::format("{:.6g} {:.6g} {:.6g}\n", s.x[i], s.z[i], r);
    if (s.x[i] < r) data += fmt::format("{:.6g} {:.6g} {:.6g}\n", s.x[i] + L, s.z[i], r);
    if (s.x[i] > L - r) data += fmt::format("{:.6g} {:.6g} {:.6g}\n", s.x[i] - L, s.z[i], r);
  }
  return data;
}

namespace {
double picture_bottom(const Scene& scene) { return -0.5 * scene.piston.stroke - scene.grains.diameter; }
}  // namespace

std::pair<int, int> snapshot_picture_size(const Scene& scene, int width) {
  const double aspect = (scene.lid_height() - picture_bottom(scene)) / scene.box.width;
  return {width, std::max(200, static_cast<int>(width * aspect) + 120)};
}

std::string snapshot_commands(const Snapshot& s, const Scene& scene, const std::string& data_file, const std::string& title,
                              int block) {
  const double L = scene.box.width, r = 0.5 * scene.grains.diameter, lid = scene.lid_height();
  const double bottom = picture_bottom(scene);
  const std::string source = gp_quote(data_file) + (block >= 0 ? fmt::format(" index {}", block) : "");
  return fmt::format(
      "set title {} noenhanced\nset size ratio -1\nset xrange [0:{}]\nset yrange [{}:{}]\nset xlabel 'x (m)'\nset ylabel 'z (m)'\n"
      "unset key\n"
      "set object 1 rect from 0,{} to {},{} fc rgb '#888888' fs solid 0.6 noborder\n"  // piston
      "set arrow 1 from 0,{} to {},{} nohead lw 3 lc rgb 'black'\n"                    // lid
      "set arrow 2 from 0,{} to 0,{} nohead dt 2 lc rgb 'gray40'\n"                    // periodic edges
      "set arrow 3 from {},{} to {},{} nohead dt 2 lc rgb 'gray40'\n"
      "plot {} using 1:2:3 with circles fs solid 0.8 lc rgb '#1f5fa8' notitle\n",
      gp_quote(title), L, bottom, lid + r, bottom, L, s.piston_z, lid, L, lid, bottom, lid, L, bottom, L, lid, source);
}

bool draw_snapshot(const Snapshot& s, const Scene& scene, const std::string& stem, const std::string& title) {
  write_text_file_atomic(stem + ".dat", "# x z radius (m); disks near an edge are drawn again across it\n" + snapshot_rows(s, scene));
  const auto [width, height] = snapshot_picture_size(scene, 1400);
  return render_figure(stem, snapshot_commands(s, scene, stem + ".dat", title), width, height);
}

bool draw_profiles(const Result& result, const std::string& stem) {
  if (result.profiles.empty()) return true;
  std::string data;
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const ProfileSet& p = result.profiles[k];
    data += fmt::format("# set {} phase [{:g}, {:g}): z n T T_x T_z\n", k, p.phase_lo, p.phase_hi);
    auto field = [&p](const char* name, std::size_t i) {
      auto it = p.field.find(name);
      return it != p.field.end() && i < it->second.size() ? it->second[i] : std::nan("");
    };
    for (std::size_t i = 0; i < p.z.size(); ++i)
      data += fmt::format("{} {} {} {} {}\n", CsvTable::num(p.z[i]), CsvTable::num(field("n", i)), CsvTable::num(field("T", i)),
                          CsvTable::num(field("T_x", i)), CsvTable::num(field("T_z", i)));
    data += "\n\n";
  }
  write_text_file_atomic(stem + ".dat", data);
  const std::string file = gp_quote(stem + ".dat");
  const std::string cmds = fmt::format(
      "set multiplot layout 1,2 title {}\n"
      "set xlabel 'n(z) (1/m^2)'\nset ylabel 'z (m)'\nset grid\nplot {} index 0 using 2:1 with linespoints title 'n'\n"
      "set xlabel 'T(z) (J)'\nplot {} index 0 using 3:1 with linespoints title 'T', '' index 0 using 4:1 with lines "
      "title 'T_x', '' index 0 using 5:1 with lines title 'T_z'\nunset multiplot\n",
      gp_quote(result.level + " level: time-averaged profiles"), file, file);
  return render_figure(stem, cmds, 1200, 600);
}

}  // namespace vgas::compare
