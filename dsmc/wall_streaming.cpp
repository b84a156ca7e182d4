#include "dsmc/wall_streaming.hpp"

#include "dsmc/wall_streaming_paths.hpp"

namespace vgas::dsmc {

template class BasicWallStreamer<walls::BoxWalls>;

}  // namespace vgas::dsmc
