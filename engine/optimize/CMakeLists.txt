# weave_optimize: `weave pattern optimize` as a library (pattern_optimize.hpp): the moves on
# a table's lattice, the training scenes' objective and the annealing search.
add_library(weave_optimize STATIC
    src/moves.cpp
    src/training_set.cpp
    src/pattern_optimize.cpp
    src/holdout.cpp
)
target_include_directories(weave_optimize PUBLIC include)
target_link_libraries(weave_optimize PUBLIC weave_compare PRIVATE weave_compile_options)
