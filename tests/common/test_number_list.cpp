// Number lists from the command line: each item checked, named with its list when it is not
// what the list takes; whole numbers read exactly.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "common/number_list.hpp"

namespace tpms {
namespace {

std::string error_of(const std::string& list, bool integers) {
  try {
    const ListItem item{.noun = "a thing (a number >= 0)", .distinct = true};
    if (integers) integer_list(list, "--things list", item);
    else number_list(list, "--things list", item);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(NumberList, ReadsEachItemAndNamesABadOne) {
  EXPECT_EQ(number_list("0,2.5,,35", "--kc list", {.noun = "x"}), (std::vector<double>{0, 2.5, 35}));
  EXPECT_EQ(error_of("1,abc", false), "--things list: 'abc' is not a thing (a number >= 0)");
  EXPECT_EQ(error_of("1,-1", false), "--things list: '-1' is not a thing (a number >= 0)");
  EXPECT_EQ(error_of("1,2,1", false), "--things list: '1' is given twice");
  EXPECT_EQ(error_of("", false), "--things list: '' is empty (allowed: one or more, each a thing (a number >= 0))");
  EXPECT_EQ(error_of("1,inf", false), "--things list: 'inf' is not a thing (a number >= 0)");
}

TEST(NumberList, WholeNumbersAreReadExactlyAndNothingElse) {
  EXPECT_EQ(integer_list("9007199254740993", "--seeds list", {.noun = "x"}),
            (std::vector<std::int64_t>{9007199254740993}));
  for (const char* bad : {"1e3", "0x10", "1.5", "99999999999999999999", "7a"})
    EXPECT_EQ(error_of(bad, true), std::string("--things list: '") + bad + "' is not a thing (a number >= 0)") << bad;
  EXPECT_THROW(integer_list("1000001", "--types", {.noun = "x", .min = 1, .max = 1e6}), Error);
  EXPECT_TRUE(integer_list("", "--types", {.noun = "x", .non_empty = false}).empty());
}

}  // namespace
}  // namespace tpms
