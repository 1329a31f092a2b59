#include "support/systemc_test_main.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace hsvsim::test {
namespace {

ExpectedReports* g_expected = nullptr;

}  // namespace

ExpectedReports::ExpectedReports(std::string type, sc_core::sc_severity severity)
    : type_(std::move(type)), severity_(severity), outer_(g_expected) {
  g_expected = this;
}

ExpectedReports::~ExpectedReports() {
  g_expected = outer_;
  EXPECT_GT(count_, 0) << "expected a SystemC report of type " << type_;
}

void handleReport(const sc_core::sc_report& report, const sc_core::sc_actions& actions) {
  for (ExpectedReports* e = g_expected; e; e = e->outer_) {
    if (report.get_severity() == e->severity_ && e->type_ == report.get_msg_type()) {
      ++e->count_;
      e->last_message_ = report.get_msg();
      return;
    }
  }
  if (report.get_severity() >= sc_core::SC_WARNING) {
    ADD_FAILURE() << "SystemC "
                  << (report.get_severity() == sc_core::SC_WARNING ? "warning" : "error") << " ["
                  << report.get_msg_type() << "] " << report.get_msg();
  }
  // Errors and fatals still stop the simulation as SystemC would.
  if (report.get_severity() >= sc_core::SC_ERROR) {
    sc_core::sc_report_handler::default_handler(report, actions);
  }
}

}  // namespace hsvsim::test

// Test discovery runs every test binary at build time: without this SystemC's banner would
// fill the build output dozens of times. Set before SystemC's main() runs.
const bool kSystemCQuiet = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  sc_core::sc_report_handler::set_handler(&hsvsim::test::handleReport);
  return RUN_ALL_TESTS();
}
