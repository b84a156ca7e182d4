#include "core/value_range.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace vgas {

static double to_number(const std::string& s, const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw InputError("command line", option, "\"" + text + "\" is not a number list; allowed: A:B:STEP, A or A,B,C");
  }
}

std::vector<double> parse_value_range(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3) throw InputError("command line", option, "\"" + text + "\": allowed form A:B:STEP");
    const double a = to_number(parts[0], option, text), b = to_number(parts[1], option, text),
                 step = to_number(parts[2], option, text);
    if (!(step > 0) || b < a) throw InputError("command line", option, "\"" + text + "\": allowed: STEP > 0 and B >= A");
    const int count = static_cast<int>(std::floor((b - a) / step + 1e-9)) + 1;
    for (int i = 0; i < count; ++i) out.push_back(a + i * step);
  } else {
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) out.push_back(to_number(p, option, text));
  }
  if (out.empty()) throw InputError("command line", option, "empty; allowed: A:B:STEP, A or A,B,C");
  for (double v : out)
    if (!(v > 0)) throw InputError("command line", option, "\"" + text + "\": values must be > 0");
  return out;
}

}  // namespace vgas
