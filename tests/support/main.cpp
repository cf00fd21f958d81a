// The doctest main of every test executable. Declared access is checked in every
// test (minnaert/engine/Access.h), and in the sandbox runs the tests start, unless
// the environment has MN_CHECK_ACCESS=0.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>

#include <minnaert/engine/Access.h>

int main(int argc, char** argv) {
    const char* env = std::getenv("MN_CHECK_ACCESS");
    const bool check = !env || std::strcmp(env, "0") != 0;
    mn::access::setChecking(check);
    setenv("MN_CHECK_ACCESS", check ? "1" : "0", 1);  // child processes (the sandbox app) alike
    doctest::Context context(argc, argv);
    return context.run();
}
