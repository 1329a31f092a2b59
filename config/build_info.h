#pragma once
// Which hsvsim made a result (docs/cli.md, "Versions"): the project's version, the git
// commit it was built from ("-dirty" when the tree had uncommitted changes, "unknown" when
// built outside a checkout) and the build type. `hsvsim --version` prints it; stats.json,
// config.json, every sweep point and results.csv record version and commit.

#include <string>

#include <nlohmann/json.hpp>

namespace hsvsim::config {

struct BuildInfo {
  std::string version, commit, build_type;
};

const BuildInfo& buildInfo();

// The key of the stamp a result carries, and the stamp: {"version": ..., "commit": ...} (as
// the JSON type of the document it goes into).
inline constexpr const char* kBuildStampKey = "hsvsim";
template <class Json = nlohmann::ordered_json>
Json buildStamp() {
  Json j;
  j["version"] = buildInfo().version;
  j["commit"] = buildInfo().commit;
  return j;
}

}  // namespace hsvsim::config
