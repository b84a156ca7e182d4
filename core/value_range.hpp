#pragma once
// "A:B:STEP" (inclusive) or "A" or "A,B,C" lists, as the CLI takes them for --layers and --freq.
#include <string>
#include <vector>

namespace vgas {

// Throws InputError naming `option` when the text is not a valid range.
std::vector<double> parse_value_range(const std::string& text, const std::string& option);

}  // namespace vgas
