// Mathematical constants, once for the whole code: pi and the degree.
// Angles are radians everywhere inside Tunica; kDegree converts at the edges
// (case files, command lines, reports): theta_rad = theta_deg * kDegree.
#pragma once

namespace tunica {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;

}  // namespace tunica
