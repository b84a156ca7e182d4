// The engines with StraightFlight, rough (spinning) disks (one translation unit per policy pair).
#include "particles/engine_laws.hpp"

VGAS_PARTICLES_INSTANTIATE(StraightFlight, true, false)
