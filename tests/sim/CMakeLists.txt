# Physics suites (CTest label `sim`): plain ug::sim, Qt Test only as the harness.
foreach(suite kubelkamunk params transport watercolour media brush)
    ug_add_test(NAME test_sim_${suite} SOURCES test_sim_${suite}.cpp SimTestUtil.h
                LIBS ug::sim LABELS sim TIMEOUT 240)
endforeach()
# The transport suite also checks a stage helper directly (the footprint's support), and the
# stage headers include their siblings by file name.
target_include_directories(test_sim_transport PRIVATE ${CMAKE_SOURCE_DIR}/sim)

# The kernel variants are whole: no helper left out of line as baseline code (objdump of a
# binary that links every stage kernel).
add_test(NAME sim_kernels_inlined COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernels_inlined.sh
         $<TARGET_FILE:test_sim_transport> ${CMAKE_SOURCE_DIR})
set_tests_properties(sim_kernels_inlined PROPERTIES LABELS sim SKIP_RETURN_CODE 77 TIMEOUT 120)
