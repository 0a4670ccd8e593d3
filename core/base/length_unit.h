// The project's length unit: what one mesh unit means (docs/CLI.md, "--unit"). Meshes carry
// no unit; 3D printing works in millimetres, so that is the default, and a 3MF says which.
#pragma once

#include <string>

namespace geotext {

enum class LengthUnit { Micrometer, Millimeter, Centimeter, Meter, Inch, Foot };

// "mm", "cm", "m", "in", "ft", "um" and the 3MF names ("millimeter", "inch", "micron", ...,
// also in the plural), any case. Throws InputError naming the accepted ones otherwise.
LengthUnit parse_length_unit(const std::string& name);
std::string unit_symbol(LengthUnit unit);    // "mm", "cm", "m", "in", "ft", "um"
std::string unit_3mf_name(LengthUnit unit);  // the 3MF core specification's: "millimeter", ...
double millimetres_per_unit(LengthUnit unit);  // 1 for mm, 25.4 for in, ...

}  // namespace geotext
