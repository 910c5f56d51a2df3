# The core library: std, GLM, Eigen and nlohmann_json only. No Qt, ever (CI checks).
add_library(kgcore STATIC
  util/result.cpp
  util/atomicfile.cpp
  util/memoryhint.cpp
  bvh/clip.cpp
  bvh/linereader.cpp
  bvh/bvhhierarchy.cpp
  bvh/bvhmotion.cpp
  bvh/bvhreader.cpp
  bvh/bvhwriter.cpp
  bvh/skeleton.cpp
  kinematics/forwardkinematics.cpp
  kinematics/batchkinematics.cpp
  kinematics/eulerangles.cpp
  kinematics/posesolve.cpp
  util/json.cpp
  translate/columns.cpp
  translate/mapping.cpp
  translate/jointnames.cpp
  translate/mappingsuggest.cpp
  translate/mappingtopology.cpp
  notation/symbolvalue.cpp
  notation/settings.cpp
  notation/score.cpp
  notation/scoreedit.cpp
  notation/scoreclipboard.cpp
  notation/editjournal.cpp
  notation/lndfile.cpp
  notation/suitescore.cpp
  translate/sectors.cpp
  translate/performerframe.cpp
  translate/notator.cpp
  translate/conversiontemplate.cpp
  translate/blendmemo.cpp
  translate/synthesisblend.cpp
  capture/kinectcsv.cpp
  capture/positionskeleton.cpp
  capture/motionfile.cpp
  translate/synthesisplan.cpp
  translate/synthesizer.cpp
)
target_include_directories(kgcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kgcore PUBLIC glm::glm Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE kg_warnings)
target_compile_definitions(kgcore PUBLIC GLM_FORCE_XYZW_ONLY)
