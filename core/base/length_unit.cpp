#include "core/base/length_unit.h"

#include <algorithm>
#include <cctype>

#include "core/base/errors.h"

namespace geotext {
namespace {

struct UnitName {
  LengthUnit unit;
  const char* symbol;
  const char* name3mf;
  double mm;
};
constexpr UnitName kUnits[] = {
    {LengthUnit::Micrometer, "um", "micron", 1e-3},     {LengthUnit::Millimeter, "mm", "millimeter", 1},
    {LengthUnit::Centimeter, "cm", "centimeter", 10},   {LengthUnit::Meter, "m", "meter", 1000},
    {LengthUnit::Inch, "in", "inch", 25.4},             {LengthUnit::Foot, "ft", "foot", 304.8},
};

const UnitName& entry(LengthUnit unit) {
  for (const UnitName& u : kUnits)
    if (u.unit == unit) return u;
  return kUnits[1];
}

}  // namespace

LengthUnit parse_length_unit(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "inches") n = "inch";
  if (n == "feet") n = "foot";
  if (n == "micrometer" || n == "micrometers") n = "micron";
  for (const UnitName& u : kUnits)
    if (n == u.symbol || n == u.name3mf || n == std::string(u.name3mf) + "s") return u.unit;
  throw InputError("unknown length unit '" + name + "': use mm, cm, m, in, ft or um");
}

std::string unit_symbol(LengthUnit unit) { return entry(unit).symbol; }
std::string unit_3mf_name(LengthUnit unit) { return entry(unit).name3mf; }
double millimetres_per_unit(LengthUnit unit) { return entry(unit).mm; }

}  // namespace geotext
