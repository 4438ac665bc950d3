// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The two pieces every `..._options_error()` function is made of: a range
// test and the message naming the field, the range and the offending value.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_OPTION_CHECKS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_OPTION_CHECKS_H

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

// "Type::field must be <what> (got <value>)", the value as a stream prints it
// (1e-12, nan, inf).
template <class T>
std::string option_error(const char* field, const char* what, const T& value) {
  std::ostringstream os;
  os << field << " must be " << what << " (got " << value << ")";
  return os.str();
}

inline bool finite_at_least(double x, double lo) {
  return std::isfinite(x) && x >= lo;
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_OPTION_CHECKS_H
