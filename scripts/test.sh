#!/usr/bin/env bash
# The tests: install what is missing, build, run the whole CTest suite. GL and GUI tests
# run under xvfb-run (each test registers its own). Extra arguments go to ctest
# (e.g. scripts/test.sh -L sim).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ug_install_packages
ug_build
say "running the tests"
cd "$UG_BUILD"
ctest --output-on-failure --timeout 900 -j "$(nproc)" "$@"
