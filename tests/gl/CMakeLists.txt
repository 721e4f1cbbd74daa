# The backend conformance suite, once per backend: GL against the CPU reference (label gl,
# needs an X server: xvfb-run), and the CPU against itself (label sim, must agree exactly).
ug_add_test(NAME test_sim_conformance SOURCES test_conformance.cpp ../sim/SimTestUtil.h
            LIBS ug::sim LABELS sim TIMEOUT 240)
if(TARGET ug::sim_gl)
    ug_add_test(NAME test_gl_conformance SOURCES test_conformance.cpp ../sim/SimTestUtil.h
                LIBS ug::sim_gl Qt6::Gui LABELS gl XVFB TIMEOUT 300)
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
