// Lengths on the command line: suffixes, the bare-number unit (mm), and clear refusals.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/units.hpp"

using tpms::Error;
using tpms::parse_length;

TEST(ParseLength, ReadsSuffixesAndGivesTheSameDoubleAsTheLiteral) {
  EXPECT_EQ(parse_length("4.5mm", "x"), 4.5e-3);
  EXPECT_EQ(parse_length("4.5", "x"), 4.5e-3);  // bare numbers are millimetres
  EXPECT_EQ(parse_length("180um", "x"), 180e-6);
  EXPECT_EQ(parse_length("0.0045m", "x"), 0.0045);
  EXPECT_DOUBLE_EQ(parse_length("0.45cm", "x"), 0.45e-2);
  EXPECT_EQ(parse_length("-5um", "x"), -5e-6);  // the sign is the caller's to judge
}

TEST(ParseLength, RefusesWhatIsNotALengthNamingIt) {
  for (const char* bad : {"abc", "", "5furlong", "mm", "nan", "1e999mm"}) {
    try {
      parse_length(bad, "--cell-size");
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--cell-size"), std::string::npos) << m;
      EXPECT_NE(m.find(bad), std::string::npos) << m;
    }
  }
}
