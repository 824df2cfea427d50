# install.consumer: cmake --install into a temporary prefix, then a consumer project built
# against it with find_package(weave) (consumer/), run on the device at hand under validation.
# Not under the sanitizers or the fuzzer's instrumentation: those libraries need their runtime,
# which a plain consumer does not link.
if(NOT WEAVE_SANITIZE AND NOT WEAVE_FUZZ)
    add_test(NAME install.consumer
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${CMAKE_BINARY_DIR}
                     ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_COMMAND})
    set_tests_properties(install.consumer PROPERTIES TIMEOUT 300 PROCESSORS 2)
endif()
