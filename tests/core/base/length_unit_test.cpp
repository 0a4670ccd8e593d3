#include "core/base/length_unit.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"

namespace geotext {
namespace {

TEST(LengthUnit, SymbolsAndThe3mfNamesParse) {
  EXPECT_EQ(parse_length_unit("mm"), LengthUnit::Millimeter);
  EXPECT_EQ(parse_length_unit("Millimeters"), LengthUnit::Millimeter);
  EXPECT_EQ(parse_length_unit("CM"), LengthUnit::Centimeter);
  EXPECT_EQ(parse_length_unit("m"), LengthUnit::Meter);
  EXPECT_EQ(parse_length_unit("inches"), LengthUnit::Inch);
  EXPECT_EQ(parse_length_unit("in"), LengthUnit::Inch);
  EXPECT_EQ(parse_length_unit("feet"), LengthUnit::Foot);
  EXPECT_EQ(parse_length_unit("micron"), LengthUnit::Micrometer);
  EXPECT_EQ(parse_length_unit("um"), LengthUnit::Micrometer);
  for (LengthUnit u : {LengthUnit::Micrometer, LengthUnit::Millimeter, LengthUnit::Centimeter,
                       LengthUnit::Meter, LengthUnit::Inch, LengthUnit::Foot}) {
    EXPECT_EQ(parse_length_unit(unit_symbol(u)), u);
    EXPECT_EQ(parse_length_unit(unit_3mf_name(u)), u);
  }
  EXPECT_EQ(unit_3mf_name(LengthUnit::Micrometer), "micron");
  EXPECT_EQ(unit_symbol(LengthUnit::Inch), "in");
  EXPECT_DOUBLE_EQ(millimetres_per_unit(LengthUnit::Inch), 25.4);
  EXPECT_DOUBLE_EQ(millimetres_per_unit(LengthUnit::Millimeter), 1.0);
  EXPECT_DOUBLE_EQ(millimetres_per_unit(LengthUnit::Meter), 1000.0);
}

TEST(LengthUnit, AnUnknownUnitNamesTheAcceptedOnes) {
  try {
    parse_length_unit("furlong");
    FAIL() << "furlong accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'furlong'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mm, cm, m, in"), std::string::npos);
  }
  EXPECT_THROW(parse_length_unit(""), InputError);
}

}  // namespace
}  // namespace geotext
