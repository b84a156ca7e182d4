#pragma once
// The same scene in LAMMPS (issue 16, docs/lammps.md): soft Hertz disks of steel stiffness whose
// normal damping gives the scene's restitution, a piston that wiggles, a fixed lid, periodic x,
// gravity. Only scenes both codes describe alike are accepted: constant r, sine waveform, smooth
// disks, no TC model (InputError naming the key otherwise).
#include <string>

#include "core/scene/scene.hpp"

namespace vgas::bench {

// Steel (what the paper's disks are; docs/lammps.md).
struct DemMaterial {
  double young = 2.0e11;  // E (Pa)
  double poisson = 0.3;
  int steps_per_contact = 50;  // time step = Hertz contact time at the fastest impact / this
};

struct LammpsCase {
  std::string input;        // the LAMMPS input script
  double time_step = 0;     // s, a whole number of steps per cycle
  long steps_per_cycle = 0;
  double contact_time = 0;  // s, Hertz, at the impact speed 2V
  int transient_cycles = 0, measured_cycles = 0;
  std::string blocks_file = "P_blocks.txt";  // one line per measured cycle: step, mean P (N/m)
};

// Hertz contact duration of two equal spheres of mass m, diameter d at normal impact speed v
// (Johnson, Contact Mechanics, Eq. 11.24; t = 2.868 (m*^2 / (R* E*^2 v))^(1/5)).
double hertz_contact_time(double mass, double diameter, const DemMaterial& material, double impact_speed);

// The LAMMPS input for `scene` (its [run] cycles and transient, unless given here). The run lengths
// are LAMMPS index variables (transient_steps, measured_steps), so `lmp -var measured_steps 100`
// shortens a run without editing the file. One `run` command: P is averaged from transient_steps on.
// `damping_input`: the number given to `damping tsuji` (default: the scene's r). LAMMPS's Tsuji
// fit turns an input of 0.9 into a restitution of 0.928 (measured, the same at 0.3 and 3 m/s and
// for wall contacts), so `vgas bench lammps` calibrates it first (restitution_probe_input).
LammpsCase lammps_case(const Scene& scene, const DemMaterial& material = {}, int transient_cycles = -1,
                       int measured_cycles = -1, double damping_input = -1);

// Two disks of the scene colliding head on at 1 m/s each with `damping tsuji` = damping_input;
// LAMMPS prints "vgas_restitution E", the measured coefficient of restitution.
std::string restitution_probe_input(const Scene& scene, const DemMaterial& material, double damping_input);

}  // namespace vgas::bench
