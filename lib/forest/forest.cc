#include "lib/forest/forest.h"

namespace depthcap::forest {

uint32_t Forest::Leaf(const Tree& tree, const DepthPatch& p, const ProbeOrigin& x) const {
  if (tree.nodes.empty()) return 0;
  int32_t at = 0;
  for (;;) {
    const SplitNode& n = tree.nodes[static_cast<size_t>(at)];
    const int32_t next = n.children[FeatureValue(p, n.feature, x) < n.threshold ? 0 : 1];
    if (next < 0) return static_cast<uint32_t>(~next);
    at = next;
  }
}

}  // namespace depthcap::forest
