# samplepatterns: the CPU library of interleaved tables. No Vulkan here.
add_library(weave_samplepatterns STATIC
    src/table.cpp
    src/table_json.cpp
    src/generator.cpp
    src/bluenoise.cpp
    src/lattice_relaxation.cpp
    src/spectral_refinement.cpp
    src/extra_dims.cpp
    src/analysis.cpp
    src/standard_tables.cpp
    src/table_report.cpp
)
target_include_directories(weave_samplepatterns PUBLIC include)
target_link_libraries(weave_samplepatterns
    PUBLIC nlohmann_json::nlohmann_json
    PRIVATE weave_compile_options)

# The shipped tables ("the fixed table of the hardware") are found by name at run time.
target_compile_definitions(weave_samplepatterns PRIVATE
    WEAVE_TABLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tables")

# Tables must come out bit for bit the same everywhere: no fused multiply-adds that some
# targets would contract and others not.
target_compile_options(weave_samplepatterns PRIVATE -ffp-contract=off)
