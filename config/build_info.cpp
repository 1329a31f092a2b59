#include "config/build_info.h"

#include "config/build_id.h"

namespace hsvsim::config {

const BuildInfo& buildInfo() {
  static const BuildInfo info{HSVSIM_BUILD_VERSION, HSVSIM_BUILD_COMMIT, HSVSIM_BUILD_TYPE};
  return info;
}

}  // namespace hsvsim::config
