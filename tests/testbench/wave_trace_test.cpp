// Waveform helpers: the --vcd-window parser and the VCD cropping that bounds a trace to a
// window of simulated time.

#include <gtest/gtest.h>

#include "testbench/wave_trace.h"

namespace hsvsim::testbench {
namespace {

TEST(WaveTrace, ParsesTimeWindows) {
  const TimeWindow w = parseTimeWindow("1.5us..2ms");
  EXPECT_EQ(w.begin, sc_core::sc_time(1.5, sc_core::SC_US));
  EXPECT_EQ(w.end, sc_core::sc_time(2, sc_core::SC_MS));
  EXPECT_EQ(parseTimeWindow("0..250ns").begin, sc_core::SC_ZERO_TIME);
  const struct {
    const char* text;
    const char* message;
  } bad[] = {{"5us", "expected T0..T1"},
             {"2ms..1ms", "T1 is before T0"},
             {"1..2us", "'1' needs a unit"},
             {"x..2us", "'x' is not a time"},
             {"1us..-2us", "'-2us' is not a time"},
             {"1us..2 parsecs", "needs a unit"}};
  for (const auto& b : bad) {
    try {
      parseTimeWindow(b.text);
      ADD_FAILURE() << b.text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos)
          << b.text << ": " << e.what();
    }
  }
}

const char* const kVcd =
    "$timescale\n     1 ps\n$end\n"
    "$scope module top $end\n"
    "$var wire    1  aaaaa  a  $end\n"
    "$var wire    8  aaaab  b [7:0]  $end\n"
    "$upscope $end\n"
    "$enddefinitions  $end\n\n"
    "$comment\nAll initial values are dumped below at time 0 sec = 0 timescale units.\n$end\n\n"
    "$dumpvars\n0aaaaa\nb0 aaaab\n$end\n\n"
    "#1000\n1aaaaa\n"
    "#2000\nb101 aaaab\n"
    "#3000\n0aaaaa\n"
    "#4000\nb111 aaaab\n";

TEST(WaveTrace, CropKeepsTheValuesAtTheStartAndTheChangesInside) {
  const std::string out =
      cropVcd(kVcd, {sc_core::sc_time(1500, sc_core::SC_PS), sc_core::sc_time(3, sc_core::SC_NS)});
  EXPECT_NE(out.find("$var wire    8  aaaab  b [7:0]  $end"), std::string::npos);
  const auto start = out.find("#1500\n$dumpvars\n");
  ASSERT_NE(start, std::string::npos) << out;
  // At 1.5 ns: a is 1 (changed at 1 ns), b still 0.
  EXPECT_NE(out.find("1aaaaa\nb0 aaaab\n$end\n", start), std::string::npos) << out;
  EXPECT_NE(out.find("#2000\nb101 aaaab\n#3000\n0aaaaa\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("#4000"), std::string::npos) << out;
  EXPECT_EQ(out.find("All initial values"), std::string::npos) << out;
}

TEST(WaveTrace, CropAfterTheLastChangeDumpsTheFinalValues) {
  const std::string out =
      cropVcd(kVcd, {sc_core::sc_time(9, sc_core::SC_NS), sc_core::sc_time(10, sc_core::SC_NS)});
  EXPECT_NE(out.find("#9000\n$dumpvars\n0aaaaa\nb111 aaaab\n$end\n"), std::string::npos) << out;
  EXPECT_THROW(cropVcd("$var wire 1 a x $end\n", {}), std::runtime_error);
}

}  // namespace
}  // namespace hsvsim::testbench
