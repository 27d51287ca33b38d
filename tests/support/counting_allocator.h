// Counts every allocation of the program it is linked into: it replaces the global operator new
// and delete (over malloc/free). Link it only into a program of its own (an allocation test), as
// the replacement holds for the whole program.
#pragma once

namespace tauwalk::test_support {

// Allocations through operator new (any form) since the program began.
long AllocationsSoFar();

}  // namespace tauwalk::test_support
