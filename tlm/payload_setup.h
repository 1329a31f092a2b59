#pragma once
// Every initiator of the model sets up its payloads the same way: a plain read or write
// of `length` contiguous bytes, no byte enables, an incomplete response.

#include <cstdint>

#include <tlm>

namespace hsvsim::mem {

inline void setUpAccess(::tlm::tlm_generic_payload& p, bool write, std::uint64_t address,
                        unsigned char* data, std::uint32_t length) {
  p.set_command(write ? ::tlm::TLM_WRITE_COMMAND : ::tlm::TLM_READ_COMMAND);
  p.set_address(address);
  p.set_data_ptr(data);
  p.set_data_length(length);
  p.set_streaming_width(length);
  p.set_byte_enable_ptr(nullptr);
  p.set_byte_enable_length(0);
  p.set_response_status(::tlm::TLM_INCOMPLETE_RESPONSE);
}

}  // namespace hsvsim::mem
