// Helpers shared by the search tests: replaying a script the way `hexdual apply --script` does.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_call.h"

namespace hexdual::test {

/// Replays `script` (parse_script + apply_operation, ids as written) on side `from` as generated and expects
/// side `to`, with the boundary fixed.
inline void expect_script_reaches(const std::string& from, const std::string& to, const std::string& script) {
  HexMesh mesh = make_bern_flip_side(from);
  for (const OperationCall& call : parse_script(script)) apply_operation(mesh, call);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, make_bern_flip_side(to), 1e-9))
      << from << " -> " << to << " script:\n" << script;
}

}  // namespace hexdual::test
