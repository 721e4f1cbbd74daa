# The render farm: a private single-node Slurm (munge, slurmctld, slurmd on 127.0.0.1, own
# ports, config and sockets in a temp dir) exports a shot in 4 array-job chunks with
# packaging/farm/underglass-slurm-export.sh; the frames must equal a local export byte for
# byte. Needs root and the Debian packages slurmctld slurmd slurm-client munge
# (scripts/packages.txt); see slurm_export_test.py for what it assumes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# underglass-cli must be built (and current) before the test: this fixture builds it, a no-op
# when it is up to date, so `ctest -L farm` also works right after configuring.
add_test(NAME farm_build_cli
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target underglass-cli)
set_tests_properties(farm_build_cli PROPERTIES LABELS farm TIMEOUT 600 FIXTURES_SETUP farm_cli)

add_test(NAME farm_slurm_export
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_export_test.py
                 --cli $<TARGET_FILE:underglass-cli>
                 --script ${CMAKE_SOURCE_DIR}/packaging/farm/underglass-slurm-export.sh)
set_tests_properties(farm_slurm_export PROPERTIES LABELS farm TIMEOUT 600
                     FIXTURES_REQUIRED farm_cli)
