add_subdirectory(cli)
if(KG_WITH_QT)
  add_subdirectory(gui)
endif()
