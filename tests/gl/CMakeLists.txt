# The backend conformance suite, once per backend: GL against the CPU reference (label gl,
# needs an X server: xvfb-run), and the CPU against itself (label sim, must agree exactly).
ug_add_test(NAME test_sim_conformance SOURCES test_conformance.cpp ../sim/SimTestUtil.h
            LIBS ug::sim LABELS sim TIMEOUT 240)
if(TARGET ug::sim_gl)
    ug_add_test(NAME test_gl_conformance SOURCES test_conformance.cpp ../sim/SimTestUtil.h
                LIBS ug::sim_gl Qt6::Gui LABELS gl XVFB TIMEOUT 480)
    target_compile_definitions(test_gl_conformance PRIVATE UG_CONFORMANCE_GL=1)
endif()
if(TARGET ug::sim_gl)
    ug_add_test(NAME test_gl_compositor SOURCES test_gl_compositor.cpp ../sim/SimTestUtil.h
                LIBS ug::sim_gl Qt6::Gui LABELS gl XVFB TIMEOUT 120)
endif()
# The OCIO display pass with core's generated shader (an integration test: links ug::core).
if(TARGET ug::sim_gl AND TARGET ug::core)
    ug_add_test(NAME test_gl_ocio SOURCES test_gl_ocio.cpp LIBS ug::sim_gl ug::core Qt6::Gui LABELS gl XVFB TIMEOUT 120)
endif()

# The CLI's --backend gl against the CPU reference, through the whole product path.
if(TARGET underglass-cli)
    find_program(XVFB_RUN_CLI xvfb-run REQUIRED)
    add_test(NAME cli_backend_gl COMMAND ${XVFB_RUN_CLI} -a -s "-screen 0 640x480x24"
        ${CMAKE_CURRENT_SOURCE_DIR}/cli_backend.sh $<TARGET_FILE:underglass-cli> ${CMAKE_SOURCE_DIR}/tests/data/sessions/brush-stroke.ugsession)
    set_tests_properties(cli_backend_gl PROPERTIES LABELS gl TIMEOUT 300)
endif()
