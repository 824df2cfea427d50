# weave_compare: `weave compare` as a library (DESIGN.md section 6): image metrics, the
# cached references (random passes; exact wheel and volume integrals), the sweep of schemes x backends x spp x filters, and its report.
if(NOT TARGET weave_render)
    return() # comparing needs the renderer
endif()
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
add_library(weave_compare STATIC
    src/metrics.cpp
    src/reference.cpp
    src/exact_reference.cpp
    src/sweep.cpp
    src/sweep_common.cpp
    src/sweep_plan.cpp
    src/sweep_run.cpp
    src/sweep_references.cpp
    src/sweep_rows.cpp
    src/random_scheme.cpp
    src/temporal_sweep.cpp
    src/moving_camera.cpp
    src/scheme.cpp
    src/render_cache.cpp
    src/study.cpp
    src/jobs.cpp
    src/job_scripts.cpp
    src/summary.cpp
    src/report_csv.cpp
    src/report_json.cpp
    src/report_html.cpp
    src/statistics.cpp
    src/insets.cpp
    src/report.cpp
)
target_include_directories(weave_compare PUBLIC include PRIVATE ${FFTW3_INCLUDE_DIR})
target_link_libraries(weave_compare
    PUBLIC weave_render weave_temporal
    PRIVATE ${FFTW3_LIBRARY} weave_compile_options)
# The plot script is found in the source tree weave was built from (WEAVE_PLOT_COMPARE
# overrides it); the version is part of every reference's cache key.
target_compile_definitions(weave_compare PRIVATE
    WEAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    WEAVE_VERSION="${PROJECT_VERSION}")
