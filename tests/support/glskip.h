#pragma once
// GL tests: skip (exit 77) where no OpenGL context can be made; under CI that is a failure.

#include "testsupport.h"
#include "widgets/glsupport.h"

#include <cstdlib>
#include <iostream>

#define KG_REQUIRE_OPENGL()                                                                        \
    do {                                                                                           \
        if (!kg::widgets::openGlAvailable()) {                                                     \
            if (kg::test::underCi())                                                               \
                FAIL("no OpenGL under CI: run the tests under xvfb-run");                          \
            std::cerr << "skipped: no OpenGL on this platform (run under xvfb-run)\n";             \
            std::exit(77);                                                                         \
        }                                                                                          \
    } while (false)
