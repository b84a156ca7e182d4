// The engines with GravityFlight, smooth disks and neighbour lists (one translation unit per policy pair).
#include "particles/engine_laws.hpp"

VGAS_PARTICLES_INSTANTIATE(GravityFlight, false, true)
