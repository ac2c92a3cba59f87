// SPDX-License-Identifier: MIT
#include "exudation/replay.hpp"

namespace sliverkit::exudation {
namespace {

/// Nothing to compute: the replay only follows C.
struct Follow {
  NoPayload entered(const std::array<Ref, 4>&) { return {}; }
  void left(const ReplayedPrestar::Facet&) {}
  void reached(int, const Offset&) {}
};

}  // namespace

ReplayedPrestar replay_prestar(const Mesh& mesh, int p, const std::vector<int>& absorbed) {
  ReplayedPrestar prestar(mesh, p);
  Follow follow;
  prestar.init(follow);
  for (int c : absorbed) prestar.absorb(c, follow);
  return prestar;
}

}  // namespace sliverkit::exudation
