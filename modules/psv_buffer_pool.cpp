#include "modules/psv_buffer_pool.h"

namespace hsvsim::modules {

PsvBufferPool::PsvBufferPool(const sc_core::sc_module_name& name, config::TimingMode mode)
    : sc_core::sc_module(name), lock("lock", mode), release("release", mode) {}

bool PsvBufferPool::isRegisterAccess(::tlm::tlm_generic_payload& p, bool write,
                                     std::uint64_t address) {
  if (p.is_write() != write) {
    p.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
  } else if (p.get_address() != address) {
    p.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
  } else if (p.get_data_length() != 4) {
    p.set_response_status(::tlm::TLM_BURST_ERROR_RESPONSE);
  } else {
    p.set_response_status(::tlm::TLM_OK_RESPONSE);
    return true;
  }
  return false;
}

void attachLineInterlock(PsvLineBuffer& buffer, PsvBufferPool& pool, PsvBufferPool::Stage stage,
                         StageWaits waits) {
  buffer.setInterlock(
      [&pool, stage, waits = std::move(waits)](std::uint64_t first, std::uint64_t last) {
        pool.holdLines(first, last, stage, waits);
      },
      [&pool, stage](std::uint64_t first, std::uint64_t last) {
        pool.releaseLines(first, last, stage);
      });
}

}  // namespace hsvsim::modules
