// doctest's main for the scene tests (GL-free: they run anywhere, no context, no display).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
