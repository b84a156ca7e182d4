// The engines with StraightFlight, smooth disks and neighbour lists (one translation unit per policy pair).
#include "particles/engine.hpp"
#include "particles/engine_entry.hpp"

VGAS_PARTICLES_INSTANTIATE(StraightFlight, false, true)
