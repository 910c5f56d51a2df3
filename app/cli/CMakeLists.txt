# The command-line tool links core alone in the notate/synthesize paths (architecture.md #1).
add_executable(kinetograph-cli main.cpp args.cpp loading.cpp bvhcommands.cpp mappingcommand.cpp notationcommands.cpp synthesiscommands.cpp rendercommand.cpp suitecommands.cpp)
target_link_libraries(kinetograph-cli PRIVATE kgcore kg_warnings)
# render draws with the widgets library: only in the Qt build (the no-Qt build says so, exit 1).
if(KG_WITH_QT)
  target_link_libraries(kinetograph-cli PRIVATE kgwidgets)
  target_compile_definitions(kinetograph-cli PRIVATE KG_CLI_RENDER)
endif()
