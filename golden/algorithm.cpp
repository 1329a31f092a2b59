#include "golden/algorithm.h"

namespace hsvsim::golden {

std::string_view algorithmKey(Algorithm a) {
  switch (a) {
    case Algorithm::BruteForce:
      return "bf";
    case Algorithm::DepthBounds:
      return "db";
    case Algorithm::Hierarchical:
      return "h";
    case Algorithm::HierarchicalBounds:
      return "hdb";
  }
  return "?";
}

std::string_view algorithmLabel(Algorithm a) {
  switch (a) {
    case Algorithm::BruteForce:
      return "BF";
    case Algorithm::DepthBounds:
      return "DB";
    case Algorithm::Hierarchical:
      return "H";
    case Algorithm::HierarchicalBounds:
      return "H+DB";
  }
  return "?";
}

std::optional<Algorithm> parseAlgorithm(std::string_view key) {
  for (Algorithm a : kAllAlgorithms) {
    if (algorithmKey(a) == key) return a;
  }
  return std::nullopt;
}

std::string algorithmKeyList(const std::vector<Algorithm>& algorithms) {
  std::string list;
  for (Algorithm a : algorithms) {
    if (!list.empty()) list += ',';
    list += algorithmKey(a);
  }
  return list;
}

}  // namespace hsvsim::golden
