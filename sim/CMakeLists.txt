# ug::sim — paint physics. Plain C++20: no Qt, no files, no colour spaces.
add_library(ugSim STATIC
    TiledGrid.h TiledGrid.cpp
    CanvasState.h CanvasState.cpp
    Pigment.h Medium.h
    CurtisPalette.h CurtisPalette.cpp
    KubelkaMunk.h KubelkaMunk.cpp
    SimParams.h SimParams.cpp
    DryingSettings.h DryingSettings.cpp
    ToolOp.h ToolOp.cpp
    Paper.h Paper.cpp
    LayerSetup.h LayerSetup.cpp
    ThreadPool.h ThreadPool.cpp
    KernelIsa.h KernelIsa.cpp
    HugePages.h HugePages.cpp
    Stepper.h
    CpuStepper.h CpuStepper.cpp
    Compositor.h Compositor.cpp
    Fill.h Fill.cpp
    ops/Window.h ops/Window.cpp
    ops/KernelDispatch.h
    ops/FootprintSampler.h ops/FootprintSampler.cpp
    ops/WaterVelocity.h ops/WaterVelocity.cpp
    ops/RelaxDivergence.h ops/RelaxDivergence.cpp
    ops/FluxTransport.h ops/FluxTransport.cpp
    ops/PaperTransfer.h ops/PaperTransfer.cpp
    ops/PushTransport.h ops/PushTransport.cpp
    ops/ToolKernels.h ops/ToolKernels.cpp
    ops/PaintDrying.h ops/PaintDrying.cpp
    brush/Vec3.h brush/HandlePose.h
    brush/BrushPreset.h brush/BrushPreset.cpp
    brush/Tuft.h brush/Tuft.cpp
    brush/BrushLoad.h brush/BrushLoad.cpp
)
add_library(ug::sim ALIAS ugSim)
ug_expose_headers(ugSim sim)
# Stage kernels include their siblings as "TiledGrid.h" etc.
target_include_directories(ugSim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ugSim PUBLIC Threads::Threads)
set_target_properties(ugSim PROPERTIES POSITION_INDEPENDENT_CODE ON)
ug_compile_options(ugSim)
# No contraction anywhere in ug::sim: a multiply and an add are never fused, so each
# instruction-set variant of the stage kernels (ops/KernelDispatch.h; AVX2 and AVX-512 have
# fused multiply-adds) rounds exactly as the baseline does. GCC's default for C++ is to fuse
# where the target can. Baseline x86-64 has no FMA, so this changes no baseline result.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(ugSim PRIVATE -ffp-contract=off)
endif()
# The stage kernels are branch-free row loops (selects, not branches). Without trapping math
# the compiler may evaluate both sides of a select and vectorise. That changes no value, so
# results stay bit-identical to the scalar definitions and to every build of them.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(ops/WaterVelocity.cpp ops/RelaxDivergence.cpp ops/FluxTransport.cpp
        ops/PaperTransfer.cpp ops/PushTransport.cpp
        PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
endif()
# The window gathers copy halo strips of a few floats per row with fixed-size loops; GCC would
# turn each back into a library call per row (loop distribution into memcpy/memset).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(ops/Window.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-loop-distribute-patterns")
endif()

# The GL compute backend (QtGui's OpenGL); plain ug::sim does not depend on it.
if(TARGET Qt6::Gui AND TARGET Qt6::OpenGL)
    add_subdirectory(gl)
endif()
