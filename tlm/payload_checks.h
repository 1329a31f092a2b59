#pragma once
// What every memory-side target of the model refuses, with the TLM-2.0 response the base
// protocol prescribes for it.

#include <cstdint>
#include <cstdio>

#include <systemc>
#include <tlm>

namespace hsvsim::mem {

struct PayloadCheck {
  ::tlm::tlm_response_status status = ::tlm::TLM_OK_RESPONSE;
  const char* reason = nullptr;  // null when the payload is acceptable
};

// Read or write, a data pointer and a non-zero length, no byte enables, no streaming.
inline PayloadCheck checkPayloadShape(const ::tlm::tlm_generic_payload& p) {
  if (!p.is_read() && !p.is_write()) {
    return {::tlm::TLM_COMMAND_ERROR_RESPONSE, "command other than read or write"};
  }
  if (p.get_data_length() == 0 || p.get_data_ptr() == nullptr) {
    return {::tlm::TLM_GENERIC_ERROR_RESPONSE, "no data (length 0 or null data pointer)"};
  }
  if (p.get_byte_enable_ptr() != nullptr) {
    return {::tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, "byte enables are not supported"};
  }
  if (p.get_streaming_width() < p.get_data_length()) {
    return {::tlm::TLM_BURST_ERROR_RESPONSE,
            "streaming (streaming width below the data length) is not supported"};
  }
  return {};
}

// Sets the payload's error response and reports the refusal as a warning of the module.
inline void refuse(const char* module, ::tlm::tlm_generic_payload& p, const PayloadCheck& check) {
  p.set_response_status(check.status);
  char message[200];
  std::snprintf(message, sizeof message, "refused %s at address 0x%llx, length %u", check.reason,
                static_cast<unsigned long long>(p.get_address()), p.get_data_length());
  SC_REPORT_WARNING(module, message);
}

}  // namespace hsvsim::mem
