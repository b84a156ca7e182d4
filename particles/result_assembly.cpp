#include "particles/result_assembly.hpp"

namespace vgas::particles {

void assemble_result(Result& out, const EngineFacts& f, const EngineConstants& c, const EventCounters& n,
                     const CycleLedger& ledger, Samplers& samplers) {
  ledger.fill(out, LedgerBox{c.L, c.N, c.mass, c.g}, f.batches);
  samplers.finish(out, ledger.cycles() > 0);
  const long long collisions = n.collisions();
  const double wall = f.wall_s, cpu = f.cpu_s;
  auto& dg = out.diagnostics;
  dg["events"] = static_cast<double>(n.events);
  dg["events_pair"] = static_cast<double>(n.pair);
  dg["events_piston"] = static_cast<double>(n.piston);
  dg["events_lid"] = static_cast<double>(n.lid);
  // With lists the "crossings" are shell exits (list rebuilds).
  dg["events_cell_crossing"] = f.lists ? 0.0 : static_cast<double>(n.crossing);
  if (f.lists) {
    dg["events_list_rebuild"] = static_cast<double>(n.crossing);
    dg["list_shell_over_d"] = f.shell / c.d;
  }
  dg["neighbour_lists"] = f.lists ? 1.0 : 0.0;
  dg["events_recheck"] = static_cast<double>(n.recheck);
  dg["events_stale"] = static_cast<double>(n.stale);
  dg["collisions"] = static_cast<double>(collisions);
  dg["tc_activations"] = static_cast<double>(n.tc_activations);
  dg["piston_floor_rebounds"] = static_cast<double>(n.floor_activations);
  dg["piston_floor_speed"] = f.piston_floor_speed;
  dg["events_per_wall_s"] = wall > 0 ? n.events / wall : 0.0;
  dg["collisions_per_wall_s"] = wall > 0 ? collisions / wall : 0.0;
  // On a shared machine the thread's CPU time is the fair measure of the engine's speed.
  dg["cpu_s"] = cpu;
  dg["events_per_cpu_s"] = cpu > 0 ? n.events / cpu : 0.0;
  dg["collisions_per_cpu_s"] = cpu > 0 ? collisions / cpu : 0.0;
  dg["bytes_per_disk"] = static_cast<double>(f.bytes_per_disk);
  dg["disks"] = c.N;
  dg["simulated_time"] = f.simulated_time;
  dg["grid_columns"] = f.grid_columns;
  dg["grid_rows"] = f.grid_rows;
  dg["piston_rows"] = f.piston_rows;
  out.cost.wall_s = wall;
  out.cost.events = n.events;
  out.cost.steps = 0;
}

}  // namespace vgas::particles
