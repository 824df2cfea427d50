# weave_add_shaders(TARGET <name> SOURCES <shader>...)
#
# Compiles each GLSL shader to SPIR-V at build time, validates it, and embeds it in a
# library <name> that registers every shader for weave::shaders::get("<path>").
#
#   SOURCES  paths relative to shaders/ (e.g. resolve/resolve.comp), or absolute paths
#            inside shaders/; the path relative to shaders/ is the shader's name. The stage
#            comes from the extension: .comp .vert .frag .geom .tesc .tese.
#
# One custom command per shader:
#   glslangValidator --target-env vulkan1.2 -V -I shaders/ ... --depfile   (includes tracked)
#   spirv-val --target-env vulkan1.2                                          (fails the build)
#   cmake -P embed_spirv.cmake                                                (the .cpp)
# Link <name> wherever the shaders are looked up; it links weave_shaders (the registry and
# the shared C++/GLSL headers under shaders/) publicly.
#
# <name> is an INTERFACE target over the static library <name>_spirv, linked whole
# (WHOLE_ARCHIVE): nothing references the generated sources by symbol, so a plain static
# link would drop their registrations.

cmake_path(GET CMAKE_CURRENT_LIST_DIR PARENT_PATH shaders_dir)
set(WEAVE_SHADERS_DIR "${shaders_dir}" CACHE INTERNAL "The GLSL tree: include root and names")
set(WEAVE_SHADERS_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/embed_spirv.cmake" CACHE INTERNAL "")

find_program(WEAVE_GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(WEAVE_SPIRV_VAL spirv-val REQUIRED)

function(weave_add_shaders)
    cmake_parse_arguments(PARSE_ARGV 0 arg "" "TARGET" "SOURCES")
    if(NOT arg_TARGET OR NOT arg_SOURCES OR arg_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "usage: weave_add_shaders(TARGET <name> SOURCES <shader>...)")
    endif()

    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${arg_TARGET}_spirv")
    set(generated)
    foreach(source IN LISTS arg_SOURCES)
        cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY "${WEAVE_SHADERS_DIR}" NORMALIZE)
        cmake_path(IS_PREFIX WEAVE_SHADERS_DIR "${source}" NORMALIZE inside)
        if(NOT inside)
            message(FATAL_ERROR "weave_add_shaders(${arg_TARGET}): ${source} is not under "
                                "${WEAVE_SHADERS_DIR}; all GLSL lives in shaders/")
        endif()
        if(NOT EXISTS "${source}")
            message(FATAL_ERROR "weave_add_shaders(${arg_TARGET}): no such shader ${source}")
        endif()
        cmake_path(RELATIVE_PATH source BASE_DIRECTORY "${WEAVE_SHADERS_DIR}" OUTPUT_VARIABLE name)
        cmake_path(GET source EXTENSION LAST_ONLY stage)
        if(NOT stage MATCHES "^\\.(comp|vert|frag|geom|tesc|tese)$")
            message(FATAL_ERROR "weave_add_shaders(${arg_TARGET}): ${name}: the extension "
                                "must name the stage (.comp .vert .frag .geom .tesc .tese)")
        endif()

        set(spv "${out_dir}/${name}.spv")
        set(cpp "${out_dir}/${name}.cpp")
        set(dep "${out_dir}/${name}.d")
        # glslangValidator exits 0 when it cannot open its output: make the folder now.
        cmake_path(GET spv PARENT_PATH spv_dir)
        file(MAKE_DIRECTORY "${spv_dir}")

        add_custom_command(
            OUTPUT "${spv}" "${cpp}"
            COMMAND ${WEAVE_GLSLANG_VALIDATOR} --quiet --target-env vulkan1.2 -V
                    -I${WEAVE_SHADERS_DIR} "${source}" -o "${spv}" --depfile "${dep}"
            COMMAND ${WEAVE_SPIRV_VAL} --target-env vulkan1.2 "${spv}"
            COMMAND ${CMAKE_COMMAND} -DSPIRV=${spv} -DOUTPUT=${cpp} -DNAME=${name}
                    -P "${WEAVE_SHADERS_EMBED_SCRIPT}"
            MAIN_DEPENDENCY "${source}"
            DEPENDS "${WEAVE_SHADERS_EMBED_SCRIPT}"
            DEPFILE "${dep}"
            COMMENT "Compiling shader ${name}"
            VERBATIM)
        list(APPEND generated "${cpp}")
    endforeach()

    add_library(${arg_TARGET}_spirv STATIC ${generated})
    target_link_libraries(${arg_TARGET}_spirv PUBLIC weave_shaders PRIVATE weave_compile_options)
    add_library(${arg_TARGET} INTERFACE)
    target_link_libraries(${arg_TARGET} INTERFACE
        "$<LINK_LIBRARY:WHOLE_ARCHIVE,${arg_TARGET}_spirv>")
endfunction()
