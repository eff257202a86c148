// The track CSV's number formatting (writeFixed): known strings for the columns' precisions,
// rounding half away from zero, the 32/64-bit paths, non-finite values and the fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "app/headless/command_support.hpp"

namespace sins::headless {
namespace {

std::string fixed(double v, int decimals) {
  char buf[kMaxFixedChars];
  return std::string(buf, writeFixed(buf, v, decimals));
}

TEST(WriteFixed, KnownStrings) {
  EXPECT_EQ(fixed(0.0, 9), "0.000000000");
  EXPECT_EQ(fixed(-0.0, 4), "0.0000");  // no "-0"
  EXPECT_EQ(fixed(1.0, 9), "1.000000000");
  EXPECT_EQ(fixed(-0.70710678118654757, 9), "-0.707106781");
  EXPECT_EQ(fixed(179.99995, 4), "180.0000");
  EXPECT_EQ(fixed(-12.34565, 4), "-12.3456");  // 123456.49999999999 units: below the tie
  EXPECT_EQ(fixed(3599.9995, 6), "3599.999500");
  EXPECT_EQ(fixed(1.2345e-7, 9), "0.000000123");
  EXPECT_EQ(fixed(2.5, 0), "3");  // half away from zero
  EXPECT_EQ(fixed(-2.5, 0), "-3");
  EXPECT_EQ(fixed(0.25, 1), "0.3");
  EXPECT_EQ(fixed(7.0, 3), "7.000");
  EXPECT_EQ(fixed(123456789.5, 1), "123456789.5");
}

TEST(WriteFixed, BeyondThirtyTwoBitsOfUnits) {
  EXPECT_EQ(fixed(4294.967296, 6), "4294.967296");  // 2^32 units
  EXPECT_EQ(fixed(-98765.4321, 6), "-98765.432100");
  EXPECT_EQ(fixed(8999999.123456, 9), "8999999.123455999");  // < 9e15 units: still fixed
}

TEST(WriteFixed, NonFiniteAndHugeValues) {
  EXPECT_EQ(fixed(std::numeric_limits<double>::quiet_NaN(), 6), "nan");
  EXPECT_EQ(fixed(std::numeric_limits<double>::infinity(), 6), "inf");
  EXPECT_EQ(fixed(-std::numeric_limits<double>::infinity(), 6), "-inf");
  EXPECT_EQ(fixed(1e300, 6), "1e+300");  // shortest round trip beyond 9e15 units
  EXPECT_LE(fixed(-1.2345678901234567e-300, 10).size(), std::size_t{kMaxFixedChars});
}

TEST(WriteFixed, AppendFixedIsTheSame) {
  std::string s = "x,";
  appendFixed(s, -1.5, 2);
  EXPECT_EQ(s, "x,-1.50");
}

}  // namespace
}  // namespace sins::headless
