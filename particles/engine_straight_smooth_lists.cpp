// The engines with StraightFlight, smooth disks and neighbour lists (one translation unit per policy pair).
#include "particles/engine_laws.hpp"

VGAS_PARTICLES_INSTANTIATE(StraightFlight, false, true)
