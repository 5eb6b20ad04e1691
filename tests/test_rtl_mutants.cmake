# The RTL mutation score (scripts/rtl_mutation.py, rtl/README.md "Mutation score") on a
# small deterministic sample: generated mutants of rtl/*.v verilated in a scratch copy and
# run against the RTL unit, board and conformance tests. A scratch build of its own and
# about a minute a mutant on the shared machine, so out of the default run
# (ctest -L rtl_mutation). The full figure: scripts/rtl_mutation.py --max 0.
add_test(NAME rtl_mutation.sample
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/rtl_mutation.py
                 --build ${CMAKE_BINARY_DIR}/rtl-mutation --max 8 --seed 7 --goal 95)
set_tests_properties(rtl_mutation.sample PROPERTIES LABELS "rtl_mutation;slow" TIMEOUT 3600)
