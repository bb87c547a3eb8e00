#pragma once
// Mathematical constants used across modules, written once.

namespace walkvio {

/// pi to the precision of a double (the same value as M_PI, which is not standard C++).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace walkvio
