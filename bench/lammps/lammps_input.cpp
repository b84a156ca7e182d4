#include "bench/lammps/lammps_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/scene/scene_error.hpp"

namespace vgas::bench {

double hertz_contact_time(double mass, double diameter, const DemMaterial& material, double impact_speed) {
  const double m_eff = mass / 2, r_eff = diameter / 4;
  const double e_eff = material.young / (2 * (1 - material.poisson * material.poisson));
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * impact_speed), 0.2);
}

namespace {
std::string contact_model(const DemMaterial& material, double damping_input) {
  // pair granular: Hertz with the material's E and nu; damping tsuji takes a restitution-like
  // number in place of the damping constant; no tangential force (smooth disks).
  return fmt::format("hertz/material {:.6g} {:.8g} {:.6g} damping tsuji tangential linear_nohistory 0.0 0.0", material.young,
                     damping_input, material.poisson);
}
}  // namespace

std::string restitution_probe_input(const Scene& s, const DemMaterial& material, double damping_input) {
  const double d = s.grains.diameter, gap = 0.05 * d, v = 1.0;
  const double dt = hertz_contact_time(s.grains.mass, d, material, 2 * v) / material.steps_per_contact;
  const long steps = static_cast<long>(std::ceil((gap / (2 * v) + 3 * hertz_contact_time(s.grains.mass, d, material, 2 * v)) / dt));
  std::string in = "units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary p p p\ncomm_modify vel yes\n";
  in += fmt::format("region box block 0 {0} 0 {0} {1} {2}\ncreate_box 1 box\n", 10 * d, -0.5 * d, 0.5 * d);
  in += fmt::format("create_atoms 1 single {} {} 0\ncreate_atoms 1 single {} {} 0\n", 4 * d, 5 * d, 5 * d + gap, 5 * d);
  in += fmt::format("set type 1 diameter {}\nset type 1 mass {}\n", d, s.grains.mass);
  in += fmt::format("velocity all set 0 0 0\ngroup left id 1\nvelocity left set {} 0 0\ngroup right id 2\nvelocity right set {} 0 0\n", v, -v);
  in += "pair_style granular\npair_coeff * * " + contact_model(material, damping_input) + "\n";
  in += "fix integrate all nve/sphere disc\nfix flat all enforce2d\n";
  in += fmt::format("timestep {}\nthermo 0\nrun {}\n", dt, steps);
  in += fmt::format("variable e equal -vx[1]/{}\nprint \"vgas_restitution ${{e}}\"\n", v);
  return in;
}

namespace {

// The scene the LAMMPS comparison can run: constant r shared by disks and walls, a sine piston,
// smooth disks, no TC model; anything else is refused naming its key.
void refuse_what_lammps_cannot_run(const Scene& s) {
  if (!s.restitution.get_if<ConstantRestitution>())
    throw_scene_error(s, "restitution.law", "the LAMMPS comparison needs law = \"constant\" (its damping gives one r)");
  if (s.wall_restitution && !s.wall_restitution->get_if<ConstantRestitution>())
    throw_scene_error(s, "wall_restitution.law", "the LAMMPS comparison needs law = \"constant\"");
  if (!std::holds_alternative<SinePiston>(s.piston_motion()))
    throw_scene_error(s, "piston.waveform", "the LAMMPS comparison needs waveform = \"sine\" (fix wall/gran wiggle is a sine)");
  if (s.rotation) throw_scene_error(s, "rotation", "the LAMMPS comparison is for smooth disks; remove [rotation]");
  if (s.tc) throw_scene_error(s, "tc", "the LAMMPS comparison has no TC model; remove [tc]");
  if (s.piston.stroke <= 0) throw_scene_error(s, "piston.stroke", "the LAMMPS comparison needs a moving piston (stroke > 0)");
  const double r = s.restitution.get_if<ConstantRestitution>()->r;
  const double r_wall = s.wall_law().get_if<ConstantRestitution>()->r;
  if (r <= 0 || r >= 1 || r_wall <= 0 || r_wall >= 1)
    throw_scene_error(s, "restitution.r", "the LAMMPS comparison needs 0 < r < 1 (a damped contact)");
  if (r_wall != r)
    throw_scene_error(s, "wall_restitution.r", "the LAMMPS comparison uses one restitution for disks and walls; remove [wall_restitution]");
}

// The disks' create_atoms lines.
std::string disk_atoms(const Scene& s) {
  const double d = s.grains.diameter, L = s.box.width, A = s.piston.stroke, z_lid = s.lid_height();
  const int N = s.disk_count();
  std::string in;
  // Disks on a square lattice of spacing 1.1 d above the piston's highest position, each moved at
  // random by up to 0.04 d in x and given Gaussian velocities of scale V/2 (as vgas starts): on an
  // exact lattice at rest every row stays symmetric in x, and the disks only bounce up and down.
  const double spacing = 1.1 * d;
  const int per_row = std::max(1, static_cast<int>(std::floor(L / spacing)));
  std::uint64_t state = s.run.seed * 0x9e3779b97f4a7c15ULL + 1;
  auto uniform = [&state] {  // a 64-bit LCG (Knuth's MMIX constants): the input is reproducible
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < N; ++i) {
    const double x = (i % per_row + 0.5) * (L / per_row) + 0.04 * d * (2 * uniform() - 1);
    const double y = 0.5 * A + 0.6 * d + (i / per_row) * spacing;
    if (y > z_lid - 0.6 * d)
      throw_scene_error(s, "box.gap", "too small to place the disks in rows for LAMMPS; allowed: a larger gap");
    in += fmt::format("create_atoms 1 single {:.9g} {:.9g} 0\n", x, y);
  }
  return in;
}

}  // namespace

LammpsCase lammps_case(const Scene& s, const DemMaterial& material, int transient_cycles, int measured_cycles,
                       double damping_input) {
  refuse_what_lammps_cannot_run(s);
  const double r = s.restitution.get_if<ConstantRestitution>()->r;
  const double r_wall = s.wall_law().get_if<ConstantRestitution>()->r;

  LammpsCase c;
  c.transient_cycles = transient_cycles >= 0 ? transient_cycles : s.run.transient;
  c.measured_cycles = measured_cycles > 0 ? measured_cycles : s.run.cycles;
  const double d = s.grains.diameter, m = s.grains.mass, L = s.box.width, A = s.piston.stroke;
  const double V = s.piston_speed();
  // The fastest impacts: a disk falling onto the piston at its top speed, relative speed ~2V.
  c.contact_time = hertz_contact_time(m, d, material, 2 * V);
  c.steps_per_cycle = static_cast<long>(std::ceil(s.period() / (c.contact_time / material.steps_per_contact)));
  c.time_step = s.period() / static_cast<double>(c.steps_per_cycle);

  // LAMMPS is 2D in x-y: vgas's z is LAMMPS's y. The piston's surface is at (A/2) sin(wt), the
  // lid's at A/2 + h (core/scene/scene.hpp). fix wall/gran wiggle moves a wall from its position y0 to
  // y0 + amplitude (1 - cos(wt)), i.e. over twice the amplitude above y0 (measured: with y0 = 0 no
  // disk was ever below 0): so y0 = -A/2, amplitude A/2, and the piston is at
  // -(A/2) cos(wt) = (A/2) sin(wt - pi/2), a quarter period behind vgas's (time averages agree).
  const double z_lid = s.lid_height(), y_lo = -0.5 * A - d, y_hi = z_lid + d;
  const int N = s.disk_count();
  std::string in;
  in += fmt::format("# LAMMPS input generated by `vgas bench lammps` from {}\n", s.source_file);
  in += fmt::format("# {} disks, n = {:g}, f = {:g} Hz, stroke {:g} m (wiggle amplitude {:g} m), r = {:g}, lid at {:g} m\n",
                    N, s.grains.layers, s.piston.frequency, A, A / 2, r, z_lid);
  in += fmt::format("# Hertz contact time at 2V = {:.4g} m/s: {:.4g} s; time step {:.6g} s ({} steps per cycle)\n", 2 * V,
                    c.contact_time, c.time_step, c.steps_per_cycle);
  in += fmt::format("variable transient_steps index {}\n", c.transient_cycles * c.steps_per_cycle);
  in += fmt::format("variable measured_steps index {}\n", c.measured_cycles * c.steps_per_cycle);
  in += "units si\ndimension 2\natom_style sphere\nboundary p f p\ncomm_modify vel yes\n";
  in += fmt::format("region box block 0 {} {} {} {} {}\n", L, y_lo, y_hi, -0.5 * d, 0.5 * d);
  in += "create_box 1 box\n";
  in += disk_atoms(s);
  in += fmt::format("set type 1 diameter {}\nset type 1 mass {}\n", d, m);
  // velocity create takes a temperature: k_B T = m (V/2)^2 per degree of freedom (SI units).
  const double speed = s.initial.speed ? *s.initial.speed : 0.5 * V;
  in += fmt::format("velocity all create {:.6g} {} dist gaussian mom yes rot no\n", m * speed * speed / 1.380649e-23,
                    1 + s.run.seed % 900000000);
  // Walls and disks share one restitution here (checked above: r_wall == r when calibrated).
  const double damping = damping_input > 0 ? damping_input : r;
  auto contact = [&](double) { return contact_model(material, damping); };
  in += fmt::format("# damping tsuji input {:.8g} for r = {:g}{}\n", damping, r,
                    damping_input > 0 ? " (calibrated by a two-disk collision in LAMMPS)" : " (not calibrated)");
  in += "pair_style granular\n";
  in += "pair_coeff * * " + contact(r) + "\n";
  in += fmt::format("neighbor {:.6g} bin\nneigh_modify delay 0 every 1 check yes\n", 0.3 * d);
  in += "fix integrate all nve/sphere disc\n";
  if (s.gravity) in += fmt::format("fix gravity all gravity {} vector 0 -1 0\n", s.gravity->g);
  in += fmt::format("fix piston all wall/gran granular {} yplane {} NULL wiggle y {} {}\n", contact(r_wall), -A / 2,
                    A / 2, s.period());
  // `contacts`: per disk, the lid's force on it (column 3 = y), summed below into the lid pressure.
  in += fmt::format("fix lid all wall/gran granular {} yplane NULL {} contacts\n", contact(r_wall), z_lid);
  in += "fix flat all enforce2d\n";
  in += fmt::format("timestep {}\n", c.time_step);
  in += "compute lid_force all reduce sum f_lid[3]\n";
  in += fmt::format("variable P equal -c_lid_force/{}\n", L);
  in += "thermo_style custom step time ke v_P\n";
  in += fmt::format("thermo {}\n", c.steps_per_cycle);
  // P on the lid (N/m) averaged over every step of each cycle after the transient: one line per
  // measured cycle. One run: a second `run` command restarts the wiggle badly (measured with
  // LAMMPS 29 Sep 2021: the mean kinetic energy fell from 5e-5 to 5e-6 J per disk at the
  // restart, the piston no longer heating the bed).
  in += "variable total_steps equal ${transient_steps}+${measured_steps}\n";
  in += "variable first_sample equal ${transient_steps}+1\n";  // else the first line would be one sample
  in += fmt::format("fix P_blocks all ave/time 1 {0} {0} v_P start ${{first_sample}} file {1}\n", c.steps_per_cycle,
                    c.blocks_file);
  in += "run ${total_steps}\n";
  c.input = in;
  return c;
}

}  // namespace vgas::bench
