// The engines with StraightFlight, smooth disks (one translation unit per policy pair).
#include "particles/engine.hpp"
#include "particles/engine_entry.hpp"

VGAS_PARTICLES_INSTANTIATE(StraightFlight, false, false)
