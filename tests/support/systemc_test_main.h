#pragma once
// The test harness of SystemC tests: sc_main runs GoogleTest with a report handler that
// turns every SystemC warning, error and fatal into a test failure, except the reports a
// test declares it expects with ExpectedReports. Each CTest entry runs one test in its own
// process, which keeps to SystemC's one elaboration per process.

#include <string>

#include <systemc>

namespace hsvsim::test {

// While alive, reports of `severity` whose message type is `type` are counted instead of
// failing the test; the destructor fails the test if none came.
class ExpectedReports {
 public:
  ExpectedReports(std::string type, sc_core::sc_severity severity);
  ~ExpectedReports();
  ExpectedReports(const ExpectedReports&) = delete;
  ExpectedReports& operator=(const ExpectedReports&) = delete;

  int count() const { return count_; }
  const std::string& lastMessage() const { return last_message_; }

 private:
  friend void handleReport(const sc_core::sc_report&, const sc_core::sc_actions&);
  std::string type_;
  sc_core::sc_severity severity_;
  int count_ = 0;
  std::string last_message_;
  ExpectedReports* outer_;
};

void handleReport(const sc_core::sc_report& report, const sc_core::sc_actions& actions);

}  // namespace hsvsim::test
