#pragma once
// One throwing helper around every SUNDIALS call (docs/architecture.md, "Examples to learn from"): a negative flag
// or a null handle becomes a RuntimeFailure naming the call, instead of flag checks everywhere.
#include <string>

#include "core/scene/errors.hpp"

namespace vgas::hydro {

inline int sundials_check(int flag, const char* call) {
  if (flag < 0) throw RuntimeFailure(std::string("hydro: SUNDIALS call ") + call + " failed with flag " + std::to_string(flag));
  return flag;
}
template <class Handle>
Handle* sundials_handle(Handle* h, const char* call) {
  if (!h) throw RuntimeFailure(std::string("hydro: SUNDIALS call ") + call + " returned no object");
  return h;
}

}  // namespace vgas::hydro
