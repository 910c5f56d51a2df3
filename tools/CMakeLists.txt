# The generator of the bundled sample motion (resources/sample/kinetograph_sample.bvh).
add_executable(kg-make-sample samplegen/main.cpp samplegen/choreography.cpp)
target_link_libraries(kg-make-sample PRIVATE kgcore kg_warnings)
# Our notation of the LabanotationSuite's captures against its own scores (docs/comparisons.md).
add_executable(kg-compare-suite comparesuite/main.cpp)
target_link_libraries(kg-compare-suite PRIVATE kgcore kg_warnings)
