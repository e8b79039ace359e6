#pragma once
// Catch2 2.13 has no SKIP. A test that cannot run here (its data is absent) prints this marker
// and returns; every discovered test carries SKIP_REGULAR_EXPRESSION "VOXLAB-SKIPPED:"
// (tests/CMakeLists.txt), so ctest reports it as skipped instead of passed.
#include <iostream>

#define VOXLAB_SKIP(why)                                                                           \
  do {                                                                                             \
    std::cout << "VOXLAB-SKIPPED: " << why << std::endl;                                           \
    return;                                                                                        \
  } while (0)
