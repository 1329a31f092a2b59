#pragma once
// Bytes per traffic class, as the DRAM and the caches report them.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tlm/statistics.h"
#include "tlm/traffic_class.h"

namespace hsvsim::mem {

using TrafficBytes = std::array<std::uint64_t, kTrafficClassCount>;

// bytes_read.<class> and bytes_written.<class> for every class, described as
// "<read_phrase> for <class> traffic" and "<written_phrase> for <class> traffic".
inline void appendTrafficBytes(std::vector<Statistic>& out, const TrafficBytes& read,
                               const TrafficBytes& written, const std::string& read_phrase,
                               const std::string& written_phrase) {
  for (std::size_t c = 0; c < kTrafficClassCount; ++c) {
    const std::string cls(trafficClassName(static_cast<TrafficClass>(c)));
    const std::string traffic = " for " + cls + " traffic";
    out.push_back(
        {"bytes_read." + cls, "bytes", read_phrase + traffic, static_cast<double>(read[c])});
    out.push_back({"bytes_written." + cls, "bytes", written_phrase + traffic,
                   static_cast<double>(written[c])});
  }
}

}  // namespace hsvsim::mem
