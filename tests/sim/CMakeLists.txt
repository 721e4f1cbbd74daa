# Physics suites (CTest label `sim`): plain ug::sim, Qt Test only as the harness.
foreach(suite kubelkamunk params transport watercolour media brush)
    ug_add_test(NAME test_sim_${suite} SOURCES test_sim_${suite}.cpp SimTestUtil.h
                LIBS ug::sim LABELS sim TIMEOUT 240)
endforeach()
