// The engines with GravityFlight, smooth disks (one translation unit per policy pair).
#include "particles/engine_laws.hpp"

VGAS_PARTICLES_INSTANTIATE(GravityFlight, false, false)
