ug_add_test(NAME tst_document SOURCES tst_document.cpp TestUtil.h LIBS ug::core LABELS core)
ug_add_test(NAME tst_store SOURCES tst_store.cpp TestUtil.h LIBS ug::core PkgConfig::SQLITE3 LABELS core)

add_executable(crash_saver crash_saver.cpp CrashRevision.h)
target_link_libraries(crash_saver PRIVATE ug::core)
ug_add_test(NAME tst_crash SOURCES tst_crash.cpp CrashRevision.h LIBS ug::core LABELS core TIMEOUT 600)
target_compile_definitions(tst_crash PRIVATE CRASH_SAVER="$<TARGET_FILE:crash_saver>")
add_dependencies(tst_crash crash_saver)
ug_add_test(NAME tst_simulation SOURCES tst_simulation.cpp TestUtil.h LIBS ug::core LABELS core)
