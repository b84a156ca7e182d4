#pragma once
// `vgas plot F.h5 --movie`: the movie frames of a result (one vibration cycle, [measure]
// movie_frames) as one animated GIF through gnuplot's gif terminal, each frame drawn like the
// snapshot figure (compare/snapshot_figure.hpp): disks to scale, the piston where it is, the lid,
// the periodic edges.
#include <string>

#include "core/run/result.hpp"

namespace vgas::compare {

// Writes STEM.dat (one block per frame) and STEM.gp (redraws with `gnuplot STEM.gp`), then the GIF
// STEM.gif atomically (gnuplot draws into a temporary that is renamed once complete). InputError
// naming `source` when the result has no frames; RuntimeFailure when gnuplot fails (script, data
// and log stay beside it).
void write_movie(const Result& result, const std::string& stem, const std::string& source);

// Hundredths of a second between frames: one cycle plays in about two seconds.
int movie_frame_delay(int frames);

}  // namespace vgas::compare
