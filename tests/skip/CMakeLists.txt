# skip.hpp's contract, checked on the probe's exit status (not through SKIP_RETURN_CODE,
# which would hide a wrong status as "skipped").
add_executable(test_skip_probe skip_probe.cpp)
target_link_libraries(test_skip_probe PRIVATE weave_catch_main weave_compile_options)
function(weave_skip_check name expected)
    add_test(NAME skip.${name}
             COMMAND sh -c "\"$<TARGET_FILE:test_skip_probe>\" \"$@\"; test $? -eq ${expected}"
                     probe ${ARGN})
endfunction()
weave_skip_check(all_skipped_exits_77 77 "[skips]")
weave_skip_check(one_ran_exits_0 0 "[skips],[runs]")
weave_skip_check(a_failure_is_no_skip 1 "[fails]")
