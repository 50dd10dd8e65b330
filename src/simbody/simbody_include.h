// Simbody's umbrella header. Included through CMake as a system header so that its deprecation
// warnings under g++ 12 do not drown our own -Wall -Wextra. Never compile it with -DNDEBUG
// (see CMakeLists.txt).
#pragma once

#include <Simbody.h>
