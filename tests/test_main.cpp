// SPDX-License-Identifier: MIT
// Catch2 (v2) main.  Random tests take their seed from SLIVERKIT_SEED (or RapidCheck's
// RC_PARAMS="seed=..."), print it, and are reproducible from it.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
