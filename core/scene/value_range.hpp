#pragma once
// "A:B:STEP" (inclusive) or "A" or "A,B,C" lists, as the CLI takes them for --layers and --freq.
#include <cstddef>
#include <string>
#include <vector>

namespace vgas {

// The most values one range may hold: a grid is validated point by point before any work, and a
// typo such as 0.5:3e6:0.5 must be refused, not allocated (issue 29: it ended in bad_alloc).
inline constexpr std::size_t max_range_values = 10000;

// Throws InputError naming `option` when the text is not a valid range. The values of A:B:STEP
// are rounded to the decimals written in A, B and STEP (0:1:0.1 gives 0.3, not
// 0.30000000000000004, so a later `--layers 0.3` names the same point); a value given twice is
// kept once, in the order first given.
std::vector<double> parse_value_range(const std::string& text, const std::string& option);

}  // namespace vgas
