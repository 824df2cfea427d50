# Fuzz targets over weave's inputs (fuzz_target.hpp). With WEAVE_FUZZ=ON (clang only, its own
# build folder: tools/fuzz) each links libFuzzer with ASan and UBSan; otherwise each links
# replay_main.cpp and ctest replays its committed seed corpus and every regression input
# (a crash, hang or sanitizer report once found and fixed) through it: fuzz.replay.<target>.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

function(weave_add_fuzz_target name)
    # regressions/<name> holds at least the empty input, which every target must take.
    set(inputs ${fuzz_dir}/corpus/${name} ${fuzz_dir}/regressions/${name})
    if(WEAVE_FUZZ)
        add_executable(fuzz_${name} fuzz_${name}.cpp)
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
        # libFuzzer itself replays the folders: -runs=0 runs every input once, then stops.
        add_test(NAME fuzz.replay.${name} COMMAND fuzz_${name} -runs=0 ${inputs})
    else()
        add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
        add_test(NAME fuzz.replay.${name} COMMAND fuzz_${name} ${inputs})
    endif()
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN} weave_compile_options)
    target_compile_definitions(fuzz_${name} PRIVATE WEAVE_FUZZ_DATA_DIR="${fuzz_dir}/data")
endfunction()

weave_add_fuzz_target(table_json weave_samplepatterns)
if(WEAVE_BUILD_ENGINE)
    weave_add_fuzz_target(scene_json weave_scene)
    weave_add_fuzz_target(gltf weave_scene)
    weave_add_fuzz_target(raw_volume weave_volume)
    weave_add_fuzz_target(cli weave_cli)
endif()
