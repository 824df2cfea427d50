# `cmake --install build --prefix P` (README, "Using weave from your own CMake project"): the
# static libraries, their public headers, the shader interop headers the public headers
# include, the shipped tables, the `weave` program and the CMake package weave::*
# (lib/cmake/weave: weaveConfig.cmake, weaveConfigVersion.cmake, weaveTargets.cmake).
#
# Which libraries: every weave_* target that weave_engine or weave_samplepatterns reaches
# through its link interface (the shader libraries included). A library added to
# engine/CMakeLists.txt's list of parts is installed with nothing more, provided that
#   - its public headers are in its folder's include/ (installed as they are), and
#   - what its public interface links outside weave is found in weaveConfig.cmake.in
#     (find_dependency).
# Anything else in a library's interface include path stops the configuration with the
# library's name, so a new layout is never installed half.
#
# The libraries' own CMakeLists stay as the build wants them: here, once, each library's
# build-tree include folders become $<BUILD_INTERFACE:...> (with the installed folder for
# consumers), and weave_compile_options (warnings, -Werror, sanitizers) is hidden behind
# $<BUILD_INTERFACE:...>, so that nothing of it reaches a consumer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WEAVE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/weave")
set(WEAVE_INSTALL_TABLESDIR "${CMAKE_INSTALL_DATADIR}/weave/tables")
# The headers that C++ and GLSL share (shaders/shared/interop.h, shaders/forward/...), which
# public headers include as "forward/forward_interop.h": a folder of their own, so that
# their short folder names stay out of the prefix's include/.
set(WEAVE_INSTALL_INTEROPDIR "${CMAKE_INSTALL_INCLUDEDIR}/weave/shader_interop")

# The weave_* targets in `target`'s link interface, unwrapped from $<LINK_ONLY:...> and
# $<LINK_LIBRARY:WHOLE_ARCHIVE,...>, appended to the list `out` (depth first, no repeats).
function(_weave_collect_libraries target out)
    set(found ${${out}})
    if(target IN_LIST found)
        return()
    endif()
    list(APPEND found ${target})
    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
    foreach(link IN LISTS links)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
        string(REGEX REPLACE "^\\$<LINK_LIBRARY:[A-Z_]+,(.*)>$" "\\1" link "${link}")
        if(link MATCHES "^weave_" AND NOT link STREQUAL "weave_compile_options" AND TARGET ${link})
            _weave_collect_libraries(${link} found)
        endif()
    endforeach()
    set(${out} ${found} PARENT_SCOPE)
endfunction()

# Makes `target` exportable and installs its headers (see the top of this file).
function(_weave_prepare_install target)
    get_target_property(includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(includes)
        set(rewritten)
        foreach(dir IN LISTS includes)
            if(dir STREQUAL WEAVE_SHADERS_DIR)
                install(DIRECTORY "${dir}/" DESTINATION "${WEAVE_INSTALL_INTEROPDIR}"
                        FILES_MATCHING PATTERN "*.h" PATTERN "test" EXCLUDE)
                list(APPEND rewritten "$<BUILD_INTERFACE:${dir}>"
                                      "$<INSTALL_INTERFACE:${WEAVE_INSTALL_INTEROPDIR}>")
            elseif(dir MATCHES "/include$" AND IS_DIRECTORY "${dir}")
                install(DIRECTORY "${dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
                        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
                list(APPEND rewritten "$<BUILD_INTERFACE:${dir}>")
            elseif(dir MATCHES "^\\$<")
                list(APPEND rewritten "${dir}") # already an install-aware expression
            else()
                message(FATAL_ERROR "cmake/weave_install.cmake: ${target}'s public include "
                                    "folder ${dir} is neither an include/ folder nor shaders/: "
                                    "say here where its headers install")
            endif()
        endforeach()
        set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${rewritten}")
    endif()

    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
    if(links)
        list(TRANSFORM links REPLACE "^weave_compile_options$"
             "$<BUILD_INTERFACE:weave_compile_options>")
        list(TRANSFORM links REPLACE "^\\$<LINK_ONLY:weave_compile_options>$"
             "$<LINK_ONLY:$<BUILD_INTERFACE:weave_compile_options>>")
        # install(EXPORT) names the targets in $<LINK_ONLY:...> weave::, but not those in
        # $<LINK_LIBRARY:...> (the shader libraries, linked whole): name them here.
        list(TRANSFORM links REPLACE "^\\$<LINK_LIBRARY:([A-Z_]+),weave_([A-Za-z0-9_]+)>$"
             "$<BUILD_INTERFACE:$<LINK_LIBRARY:\\1,weave_\\2>>;$<INSTALL_INTERFACE:$<LINK_LIBRARY:\\1,weave::\\2>>")
        set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${links}")
    endif()

    string(REGEX REPLACE "^weave_" "" export_name ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endfunction()

set(weave_installed_libraries)
foreach(root weave_samplepatterns weave_engine)
    _weave_collect_libraries(${root} weave_installed_libraries)
endforeach()
foreach(library IN LISTS weave_installed_libraries)
    _weave_prepare_install(${library})
endforeach()

set(weave_installed_programs)
if(TARGET weave)
    list(APPEND weave_installed_programs weave)
endif()

install(TARGETS ${weave_installed_libraries} ${weave_installed_programs}
        EXPORT weaveTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT weaveTargets NAMESPACE weave:: DESTINATION "${WEAVE_INSTALL_CMAKEDIR}")

# The shipped tables, found at run time through WEAVE_TABLES_DIR (weave_TABLES_DIR in the
# package).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/samplepatterns/tables/"
        DESTINATION "${WEAVE_INSTALL_TABLESDIR}" FILES_MATCHING PATTERN "*.json")

# The dependencies weaveConfig.cmake finds for the public interfaces: those of the libraries
# that this configuration builds.
set(WEAVE_PACKAGE_ENGINE ${WEAVE_BUILD_ENGINE})
configure_package_config_file(
    "${CMAKE_CURRENT_LIST_DIR}/weaveConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/weaveConfig.cmake"
    INSTALL_DESTINATION "${WEAVE_INSTALL_CMAKEDIR}"
    PATH_VARS WEAVE_INSTALL_TABLESDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/weaveConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/weaveConfig.cmake"
              "${PROJECT_BINARY_DIR}/weaveConfigVersion.cmake"
        DESTINATION "${WEAVE_INSTALL_CMAKEDIR}")
