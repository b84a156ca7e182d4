#pragma once
// Bit-for-bit equality of results in tests, NaN (an empty profile bin, an unknown value) equal to NaN.
#include <cmath>
#include <vector>

namespace vgas_test {

inline bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
inline bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace vgas_test
