#pragma once
// The walls of the steady model: which wall types may close the box at each end. A wall is one file
// with the operations of `SteadyWall` (hydro/boundary.hpp) and one entry here; the model reaches it
// only through `Boundary` (docs/architecture.md, "How to add a hydro wall").
#include "hydro/boundary.hpp"
#include "hydro/isothermal_wall.hpp"
#include "hydro/lid_wall.hpp"
#include "hydro/piston_wall.hpp"

namespace vgas::hydro {

using BottomWall = Boundary<PistonWall, IsothermalWall>;
using TopWall = Boundary<LidWall, IsothermalWall>;  // each a SteadyLid: they give Delta I

}  // namespace vgas::hydro
