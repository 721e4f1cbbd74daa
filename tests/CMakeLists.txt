# Qt Test suites, one folder per library, plus benchmarks/ (built, not run by CI).
foreach(dir sim core input ui export farm packaging)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
if(UG_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
