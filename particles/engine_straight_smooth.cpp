// The engines with StraightFlight, smooth disks (one translation unit per policy pair).
#include "particles/engine_laws.hpp"

VGAS_PARTICLES_INSTANTIATE(StraightFlight, false, false)
