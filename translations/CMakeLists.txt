# translations — Qt Linguist sources (.ts, one per language) compiled into .qm files.
#
# The .qm files are written to <build>/share/underglass/translations, the same place relative
# to <build>/app/underglass as the installed ones are to /usr/bin/underglass, so the build
# tree runs translated without installing. packaging/ installs UG_QM_FILES.
#
# The strings are every tr()/translate() of ui/, app/ and core/. After changing strings:
#     cmake --build build --target ug_update_translations
# then translate what lupdate marked unfinished (Qt Linguist, or by hand in the .ts), and
# remove what it marked vanished/obsolete. tests/packaging (tst_translations_complete)
# fails while a .ts is behind the sources.
set(UG_LANGUAGES nl fr)
set(UG_TS_FILES)
foreach(lang ${UG_LANGUAGES})
    list(APPEND UG_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/underglass_${lang}.ts)
endforeach()
# English is the sources' language; it needs only the plural forms ("%n frame(s)" reads
# "1 frame", "2 frames"): lupdate -pluralonly. The application falls back to it for a
# language it has no translation for.
set(UG_PLURAL_TS ${CMAKE_CURRENT_SOURCE_DIR}/underglass_en.ts)
set(UG_TRANSLATIONS_DIR ${CMAKE_BINARY_DIR}/share/underglass/translations)
set(UG_LUPDATE_DIRS ui app core input)
set(UG_LUPDATE_OPTIONS -locations none -no-ui-lines)

# Each .qm also holds every message under the context "ug::any", where the application's
# translator looks when the caller's context misses (see add_fallback_context.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(qm_files)
foreach(ts ${UG_TS_FILES} ${UG_PLURAL_TS})
    get_filename_component(base ${ts} NAME_WE)
    set(qm ${UG_TRANSLATIONS_DIR}/${base}.qm)
    set(full_ts ${CMAKE_CURRENT_BINARY_DIR}/${base}.ts)
    add_custom_command(OUTPUT ${qm}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${UG_TRANSLATIONS_DIR}
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/add_fallback_context.py ${ts} ${full_ts}
        COMMAND Qt6::lrelease -silent -nounfinished ${full_ts} -qm ${qm}
        DEPENDS ${ts} ${CMAKE_CURRENT_SOURCE_DIR}/add_fallback_context.py Qt6::lrelease
        COMMENT "Compiling ${base}.qm")
    list(APPEND qm_files ${qm})
endforeach()
add_custom_target(ug_translations ALL DEPENDS ${qm_files})
set(UG_QM_FILES ${qm_files} PARENT_SCOPE)
set(UG_TRANSLATIONS_DIR ${UG_TRANSLATIONS_DIR} PARENT_SCOPE)

# Not part of ALL: rewrites the .ts files in the source tree.
add_custom_target(ug_update_translations
    COMMAND Qt6::lupdate ${UG_LUPDATE_OPTIONS} ${UG_LUPDATE_DIRS} -ts ${UG_TS_FILES}
    COMMAND Qt6::lupdate ${UG_LUPDATE_OPTIONS} -pluralonly ${UG_LUPDATE_DIRS} -ts ${UG_PLURAL_TS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Updating the .ts files from the sources"
    VERBATIM)
