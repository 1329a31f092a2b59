#pragma once
// The functional-coverage bins the design cannot reach, each waived with the reason why
// (docs/verification.md, "Goal and closure"): reports list them as waived, not as holes, and
// count them apart. A waived bin that is hit means its reason is wrong, and the reports say
// so.

#include <string>

namespace hsvsim::report {

// Why bin `bin` of point `point` cannot be hit; empty when it is not waived.
std::string waiverOf(const std::string& point, const std::string& bin);

}  // namespace hsvsim::report
