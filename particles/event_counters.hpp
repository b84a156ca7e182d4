#pragma once
// The engine's event counters: incremented in the hot loop (members of Engine<E>, in the order they
// always had there), read by the Zeno guard's bound and by the Result assembly.
namespace vgas::particles {

struct EventCounters {
  long long events = 0;      // every event popped from the queue, bookkeeping included
  long long pair = 0, piston = 0, lid = 0;  // collisions
  long long crossing = 0;    // cell crossings (cells) or shell exits (lists)
  long long recheck = 0;     // the once-per-period re-examination of a disk in a piston row
  long long stale = 0;       // events found invalid when they fired
  long long tc_activations = 0, floor_activations = 0;
  double max_overlap = 0;    // in units of d, the largest seen at any collision or check
  long long cycle_start_events = 0;
  long long collisions() const { return pair + piston + lid; }
};

}  // namespace vgas::particles
