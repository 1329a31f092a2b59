#include "modules/twin_disagreement.h"

#include <systemc>

namespace hsvsim::modules {

void reportTwinDisagreement(const std::string& block, const std::string& where,
                            const std::string& rtl, const std::string& tlm) {
  SC_REPORT_ERROR(kTwinDisagreement, (block + ": the RTL and its TLM twin disagree first at " +
                                      where + ", at " + sc_core::sc_time_stamp().to_string() +
                                      ": the RTL gives " + rtl + ", the TLM twin " + tlm)
                                         .c_str());
}

}  // namespace hsvsim::modules
