// Physical quantities with units, converted to CGS (cm, g, s, dyn, rad).
//
// A case.yaml value may be a plain number (already CGS) or a string
// "<number> <unit>", e.g. "80 mmHg", "3.0 mL/s", "127.52 kPa", "0.04 P",
// "47 deg", "2 mm". The number may be a fraction "<a>/<b>" without spaces
// ("1/3", "2/9 mm"). The expected dimension is given by the caller; a unit of
// another dimension ("80 mmHg" for a length) or an unknown unit is refused
// with an InputError naming the file and key.
#pragma once
#include <string>

namespace tunica {

/// Dimension as exponents of (length L, mass M, time T); angles are
/// dimensionless with the extra flag so that "deg" is accepted.
enum class Dimension {
  kDimensionless,
  kAngle,          // rad; accepts deg, rad
  kLength,         // cm; accepts m, cm, mm, um
  kTime,           // s; accepts s, ms
  kPressure,       // dyn/cm^2 = Ba; accepts Pa, kPa, MPa, mmHg, Ba, dyn/cm^2
  kFlowRate,       // cm^3/s; accepts mL/s, mL/min, L/min, cm^3/s
  kViscosity,      // P = dyn s/cm^2 = g/(cm s); accepts P, cP, Pa s, Pa*s
  kDensity,        // g/cm^3; accepts g/cm^3, g/mL, kg/m^3
  kResistance,     // dyn s/cm^5; accepts dyn s/cm^5, dyn*s/cm^5, mmHg s/mL, Pa s/m^3
  kCompliance,     // cm^5/dyn; accepts cm^5/dyn, mL/mmHg, m^3/Pa
  kVelocity,       // cm/s; accepts cm/s, m/s, mm/s
  kFrequency,      // 1/s; accepts Hz, 1/s
};

/// Name of a dimension for messages ("length", "pressure", ...).
std::string dimension_name(Dimension d);

/// Parses `text` as a quantity of dimension `dim` and returns its CGS value.
/// `file` and `key` only serve the error message.
double parse_quantity(const std::string& text, Dimension dim, const std::string& file,
                      const std::string& key);

}  // namespace tunica
