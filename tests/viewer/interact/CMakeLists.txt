# The interaction logic of hes-view, driven by synthetic events and times (no window, no GL).
# The home-view test compares with render::ViewCamera; its source is compiled in (it is plain
# glm arithmetic) so that these tests need neither GL nor the renderer's build.
file(GLOB interact_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
hes_add_test(interact_tests
  SOURCES ${interact_test_sources} ${PROJECT_SOURCE_DIR}/viewer/render/src/ViewCamera.cpp
  LIBRARIES hes_interact)
target_include_directories(interact_tests PRIVATE ${PROJECT_SOURCE_DIR}/viewer/render/include)
