#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/scpi.hpp"

namespace accelcal::instruments {
namespace {

FaultKind fault_of(void (*f)()) {
  try {
    f();
  } catch (const InstrumentError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no InstrumentError";
  return FaultKind::instrument;
}

// The reply formats of a 34401A (its manual's examples: +9.99047000E-02 style NR3).
TEST(Scpi, Numbers) {
  EXPECT_DOUBLE_EQ(parse_scpi_number("+9.99047000E-02\n", "dmm"), 9.99047e-2);
  EXPECT_DOUBLE_EQ(parse_scpi_number("-1.23456789E+00\r\n", "dmm"), -1.23456789);
  EXPECT_DOUBLE_EQ(parse_scpi_number(" 42 ", "dmm"), 42.0);
  EXPECT_DOUBLE_EQ(parse_scpi_number("0.5", "dmm"), 0.5);
  const auto v = parse_scpi_readings("+1.0E-01,-2.5E-02,+3.0E+00\n", "dmm");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[1], -0.025);
}

// Overload (+-9.9E+37) is a fault, never a number; garbage names itself with control
// characters escaped.
TEST(Scpi, OverloadAndGarbage) {
  EXPECT_EQ(fault_of([] { parse_scpi_number("+9.90000000E+37", "dmm"); }), FaultKind::out_of_range);
  EXPECT_EQ(fault_of([] { parse_scpi_number("-9.9E37", "dmm"); }), FaultKind::out_of_range);
  EXPECT_EQ(fault_of([] { parse_scpi_readings("+1.0E-01,+9.9E+37", "dmm"); }),
            FaultKind::out_of_range);
  for (const char* bad : {"", "abc", "1.0V", "1,,2", "nan", "inf", "+", "1e999", "\x01\x02"}) {
    SCOPED_TRACE(bad);
    try {
      parse_scpi_readings(bad, "DMM a");
      FAIL();
    } catch (const InstrumentError& e) {
      EXPECT_EQ(e.kind(), FaultKind::garbled);
      EXPECT_EQ(std::string(e.what()).rfind("DMM a: garbled reply: ", 0), 0u) << e.what();
    }
  }
  try {
    parse_scpi_number("\x01OK", "dmm");
  } catch (const InstrumentError& e) {
    EXPECT_NE(std::string(e.what()).find("'\\x01OK'"), std::string::npos) << e.what();
  }
}

TEST(Scpi, ErrorQueueAndIdentification) {
  const auto none = parse_scpi_error("+0,\"No error\"\n", "dmm");
  EXPECT_EQ(none.code, 0);
  EXPECT_EQ(none.message, "No error");
  const auto e = parse_scpi_error("-113,\"Undefined header\"", "dmm");
  EXPECT_EQ(e.code, -113);
  EXPECT_EQ(e.message, "Undefined header");
  EXPECT_EQ(fault_of([] { parse_scpi_error("No error", "dmm"); }), FaultKind::garbled);
  const auto id = parse_identification("HEWLETT-PACKARD,34401A,0,11-5-2\n", "dmm");
  EXPECT_EQ(id.manufacturer, "HEWLETT-PACKARD");
  EXPECT_EQ(id.model, "34401A");
  EXPECT_EQ(id.firmware, "11-5-2");
  EXPECT_EQ(fault_of([] { parse_identification("34401A", "dmm"); }), FaultKind::garbled);
}

TEST(Scpi, TransientFaults) {
  EXPECT_TRUE(is_transient(FaultKind::timeout));
  EXPECT_TRUE(is_transient(FaultKind::disconnected));
  EXPECT_TRUE(is_transient(FaultKind::garbled));
  EXPECT_FALSE(is_transient(FaultKind::out_of_range));
  EXPECT_FALSE(is_transient(FaultKind::instrument));
}

}  // namespace
}  // namespace accelcal::instruments
