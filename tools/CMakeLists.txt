# The generator of the bundled sample motion (resources/sample/kinetograph_sample.bvh).
add_executable(kg-make-sample samplegen/main.cpp samplegen/choreography.cpp)
target_link_libraries(kg-make-sample PRIVATE kgcore kg_warnings)
