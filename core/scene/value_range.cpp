#include "core/scene/value_range.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/scene/errors.hpp"

namespace vgas {
namespace {

double to_number(const std::string& s, const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw InputError("command line", option, "\"" + text + "\" is not a number list; allowed: A:B:STEP, A or A,B,C");
  }
}

// The decimals a number is written with: "0.25" 2, "1e-3" 3, "2.5e1" 0, "20" 0.
int written_decimals(const std::string& s) {
  const std::size_t e = s.find_first_of("eE");
  const std::string mantissa = s.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  const int fraction = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  int exponent = 0;
  if (e != std::string::npos) try {
      exponent = std::stoi(s.substr(e + 1));
    } catch (const std::exception&) {
      exponent = 0;
    }
  return std::clamp(fraction - exponent, 0, 17);
}

}  // namespace

std::vector<double> parse_value_range(const std::string& text, const std::string& option) {
  std::vector<double> values;
  const std::string too_many = fmt::format("\"{}\" holds more than {} values; allowed: at most {}", text, max_range_values,
                                           max_range_values);
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3) throw InputError("command line", option, "\"" + text + "\": allowed form A:B:STEP");
    const double a = to_number(parts[0], option, text), b = to_number(parts[1], option, text),
                 step = to_number(parts[2], option, text);
    if (!(step > 0) || b < a) throw InputError("command line", option, "\"" + text + "\": allowed: STEP > 0 and B >= A");
    const double steps = std::floor((b - a) / step + 1e-9);
    if (!(steps < static_cast<double>(max_range_values))) throw InputError("command line", option, too_many);
    const int decimals = std::max({written_decimals(parts[0]), written_decimals(parts[1]), written_decimals(parts[2])});
    for (int i = 0; i <= static_cast<int>(steps); ++i)
      values.push_back(std::stod(fmt::format("{:.{}f}", a + i * step, decimals)));
  } else {
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) {
      values.push_back(to_number(p, option, text));
      if (values.size() > max_range_values) throw InputError("command line", option, too_many);
    }
  }
  if (values.empty()) throw InputError("command line", option, "empty; allowed: A:B:STEP, A or A,B,C");
  for (double v : values)
    if (!(v > 0)) throw InputError("command line", option, "\"" + text + "\": values must be > 0");
  std::vector<double> out;  // each value once: a repeated value was computed once per repeat
  std::set<double> seen;
  for (double v : values)
    if (seen.insert(v).second) out.push_back(v);
  return out;
}

}  // namespace vgas
