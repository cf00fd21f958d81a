// The doctest main of every test executable. Declared access is checked in every
// test (minnaert/engine/Access.h), and in the sandbox runs the tests start.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>

#include <minnaert/engine/Access.h>

int main(int argc, char** argv) {
    mn::access::setChecking(true);
    setenv("MN_CHECK_ACCESS", "1", 1);  // child processes (the sandbox app) check too
    doctest::Context context(argc, argv);
    return context.run();
}
