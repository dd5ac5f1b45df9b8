#pragma once
// The resolved tree behind Hierarchy: per node its compiled net and what each
// child place of that net runs (a child node or a primitive action).

#include <memory>
#include <string>
#include <vector>

#include "compiled_net.h"
#include "petrel/cortex/action_args.h"
#include "petrel/cortex/hierarchy.h"

namespace petrel::cortex::internal {

struct ChildBinding {
  enum class Kind { kNet, kAction };
  Kind kind = Kind::kNet;
  int node = -1;    // kNet: the child node
  int action = -1;  // kAction: index into HierarchyData::actions
  // kAction: the arguments its place gives, as written (checked against the
  // manifest by the loader when it had the registry, bound by the executor).
  std::vector<std::pair<std::string, ArgValue>> args;
};

struct HierarchyNodeData {
  Hierarchy::Node info;
  std::shared_ptr<const CompiledNet> net;
  std::vector<ChildBinding> children;  // per child slot of `net`
  std::vector<int> predicates;  // per predicate pair of `net`: index into HierarchyData::predicates
  bool is_macro = false;        // started by a macro. place
};

struct HierarchyData {
  std::vector<HierarchyNodeData> nodes;  // node 0 is the root; parents before children
  std::vector<std::string> predicates;   // sorted
  std::vector<std::string> actions;      // sorted
  std::vector<Diagnostic> warnings;
};

}  // namespace petrel::cortex::internal
