add_subdirectory(weave)
if(WEAVE_BUILD_DEMO AND WEAVE_BUILD_ENGINE)
    add_subdirectory(demo)
endif()
