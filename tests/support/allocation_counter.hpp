// Counts heap allocations: linking allocation_counter.cpp into a test binary replaces the global
// operator new. Its own translation unit, so that the compiler cannot inline the replacement
// into callers (which makes GCC 12 misreport new/free mismatches).
#pragma once

namespace test_support {
long allocations();
}
