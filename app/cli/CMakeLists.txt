# The command-line tool links core alone in the notate/synthesize paths (architecture.md #1).
add_executable(kinetograph-cli main.cpp args.cpp loading.cpp bvhcommands.cpp mappingcommand.cpp notationcommands.cpp synthesiscommands.cpp)
target_link_libraries(kinetograph-cli PRIVATE kgcore kg_warnings)
